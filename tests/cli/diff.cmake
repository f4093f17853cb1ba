# glint diff: exit codes 0 pass, 1 fail, 2 usage, 3 size/channel mismatch, 4 file error, 5 warn, on
# images written by the test_diff case "write the glint diff CLI fixture images" (a CTest
# fixture, so these run after it even with ctest -j).
add_test(NAME "cli: diff fixtures"
         COMMAND test_diff "--test-case=write the glint diff CLI fixture images"
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties("cli: diff fixtures" PROPERTIES FIXTURES_SETUP glint_diff_images)

set(D test-scratch/diff-cli)
# glint_diff_test(NAME CODE REGEX args...): a glint_cli_test that needs the fixture.
function(glint_diff_test name code regex)
  glint_cli_test(diff-${name} ${code} "${regex}" diff ${ARGN})
  set_tests_properties("cli: diff-${name}" PROPERTIES FIXTURES_REQUIRED glint_diff_images)
endfunction()

glint_diff_test(identical 0 "^PASS" ${D}/ref.exr ${D}/same.exr)
glint_diff_test(one-pixel 1 "^FAIL: 1 pixel \\(6.25%\\) over fail" ${D}/ref.exr ${D}/one-pixel.exr)
glint_diff_test(one-pixel-where 1 "at \\(2, 1\\) channel G" ${D}/ref.exr ${D}/one-pixel.exr)
glint_diff_test(one-pixel-percent-warns 5 "^WARN" ${D}/ref.exr ${D}/one-pixel.exr --failpercent 10)
glint_diff_test(one-pixel-hardfail 1 "over hardfail 0.05"
                ${D}/ref.exr ${D}/one-pixel.exr --failpercent 10 --hardfail 0.05)
glint_diff_test(slight-fails 1 "^FAIL: 16 pixels" ${D}/ref.exr ${D}/slight.exr)
glint_diff_test(slight-warns 5 "^WARN: 16 pixels \\(100%\\) over warn 1e-05"
                ${D}/ref.exr ${D}/slight.exr --fail 1e-3 --warn 1e-5)
glint_diff_test(slight-passes 0 "^PASS" ${D}/ref.exr ${D}/slight.exr --fail 1e-3 --warn 1e-3)
glint_diff_test(nan 1 "^FAIL: non-finite values.*\\(3, 0\\) channel R" ${D}/ref.exr ${D}/nan.exr)
glint_diff_test(nan-loose 1 "^FAIL: non-finite"
                ${D}/nan.exr ${D}/ref.exr --fail 1e9 --failpercent 100 --allow-nonfinite)
glint_diff_test(nan-both 1 "^FAIL: non-finite" ${D}/nan.exr ${D}/nan-same.exr)
glint_diff_test(nan-both-allowed 0 "^PASS" ${D}/nan.exr ${D}/nan-same.exr --allow-nonfinite)
glint_diff_test(inf 1 "^FAIL: non-finite.*channel B" ${D}/ref.exr ${D}/inf.exr)
glint_diff_test(size 3 "^MISMATCH: size differs: A is 4x4, B is 4x5" ${D}/ref.exr ${D}/size.exr)
glint_diff_test(size-loose 3 "^MISMATCH" ${D}/ref.exr ${D}/size.exr --failpercent 100 --fail 1e9)
glint_diff_test(channel-names 3 "^MISMATCH: channels differ" ${D}/ref.exr ${D}/xyz.exr)
glint_diff_test(extra-channel 3 "only in B: A" ${D}/ref.exr ${D}/rgba.exr)
glint_diff_test(channels-option 0 "^PASS" ${D}/ref.exr ${D}/rgba.exr --channels R,G,B)
glint_diff_test(channels-missing 3 "channel A missing in A" ${D}/ref.exr ${D}/rgba.exr --channels A)
glint_diff_test(heat-map-not-png 2 "-o .*heat.exr: the file is written as png, so its name must end in .png"
                ${D}/ref.exr ${D}/same.exr -o ${D}/heat.exr)
glint_diff_test(missing-file 4 "^FILE ERROR: .*nope.exr: no such file" ${D}/ref.exr ${D}/nope.exr)
glint_diff_test(junk-file 4 "^FILE ERROR: .*junk.exr" ${D}/junk.exr ${D}/ref.exr)
glint_diff_test(json 1 "\"verdict\": \"FAIL\"" ${D}/ref.exr ${D}/one-pixel.exr --json)
glint_diff_test(heat-map 1 "heat map: .*heat.png \\(inferno, 0 at black .. 0.0999"
                ${D}/ref.exr ${D}/one-pixel.exr -o ${D}/heat.png)
glint_diff_test(heat-map-unwritable 4 "cannot write heat map"
                ${D}/ref.exr ${D}/one-pixel.exr -o ${D}/junk.exr/heat.png)
glint_diff_test(bad-threshold 2 "--fail must be a number" ${D}/ref.exr ${D}/same.exr --fail x)
glint_diff_test(one-argument 2 "missing argument" ${D}/ref.exr)
glint_diff_test(help 0 "exit|pass" --help)

# Issue 24: a half EXR against the float EXR of the same values (oiiotool makes both).
add_test(NAME "cli: diff half and float EXRs"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/exr_channels.sh $<TARGET_FILE:glint>
                 ${CMAKE_BINARY_DIR}/test-scratch/exr-channels
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# --metric flip (src/cli/diff_flip.h): LDR-FLIP for PNGs, HDR-FLIP for EXRs, the figures, the
# thresholds, the exposure fallback's message, the heat map and what it refuses.
glint_diff_test(flip-identical 0 "^  mean: +0$"
                ${D}/flip-a.png ${D}/flip-a.png --metric flip)
glint_diff_test(flip-figures 0 "^  max: +0\\.[0-9]+ at \\(3[0-2], 2[0-2]\\)$"
                ${D}/flip-a.png ${D}/flip-b.png --metric flip)
glint_diff_test(flip-fail-mean 1 "^FAIL: FLIP mean 0\\.[0-9]+ over 0\\.001$"
                ${D}/flip-a.png ${D}/flip-b.png --metric flip --fail-flip-mean 0.001)
glint_diff_test(flip-fail-p95 1 "^FAIL: FLIP 95th percentile 0\\.[0-9]+ over 0$"
                ${D}/flip-lit.exr ${D}/flip-brighter.exr --metric flip --fail-flip-p95 0)
glint_diff_test(flip-under-thresholds 0 "^  fail if p95 > +0\\.9$"
                ${D}/flip-a.png ${D}/flip-b.png --metric flip --fail-flip-mean 0.5 --fail-flip-p95 0.9)
glint_diff_test(flip-hdr-fallback 0 "HDR-FLIP, 67 ppd, exposures .* \\(automatic. the reference's median luminance is 0 \\(2400 of 3072 pixels black\\): the stop exposure is from the median of its 672 pixels with luminance > 0\\)"
                ${D}/flip-lit.exr ${D}/flip-brighter.exr --metric flip)
glint_diff_test(flip-exposure-given 0 "one exposure 0 \\(given\\)"
                ${D}/flip-lit.exr ${D}/flip-brighter.exr --metric flip --exposure 0,0,1)
glint_diff_test(flip-exposure-negative 0 "exposures -2 to 6 in 9 steps \\(given\\)"
                ${D}/flip-lit.exr ${D}/flip-brighter.exr --metric flip --exposure=-2,6,9)
glint_diff_test(flip-ppd 0 "LDR-FLIP \\(sRGB input\\), 30 ppd"
                ${D}/flip-a.png ${D}/flip-b.png --metric flip --ppd 30)
glint_diff_test(flip-json 1 "\"weighted_median\": 0\\.[0-9]+"
                ${D}/flip-a.png ${D}/flip-b.png --metric flip --fail-flip-mean 0.001 --json)
glint_diff_test(flip-heat-map 0 "heat map: .*flip-heat.png \\(FLIP error, magma"
                ${D}/flip-a.png ${D}/flip-b.png --metric flip -o ${D}/flip-heat.png)
glint_diff_test(flip-nan 1 "^FAIL: a NaN at \\(5, 7\\) in channel G of the test image: FLIP is not defined for it"
                ${D}/flip-lit.exr ${D}/flip-nan.exr --metric flip)
glint_diff_test(flip-size 3 "^MISMATCH: sizes differ" ${D}/ref.exr ${D}/size.exr --metric flip)
glint_diff_test(flip-no-rgb 3 "^MISMATCH: FLIP compares R, G, B. the test image has X,Y,Z"
                ${D}/ref.exr ${D}/xyz.exr --metric flip)
glint_diff_test(flip-missing-file 4 "^FILE ERROR: .*nope.exr" ${D}/ref.exr ${D}/nope.exr --metric flip)
glint_diff_test(flip-png-against-exr 2 "is an 8-bit sRGB PNG" ${D}/flip-a.png ${D}/ref.exr --metric flip)
glint_diff_test(flip-bad-metric 2 "--metric takes 'pixel' or 'flip', got 'psnr'"
                ${D}/ref.exr ${D}/same.exr --metric psnr)
glint_diff_test(flip-pixel-option 2 "--fail is for the per-pixel metric"
                ${D}/ref.exr ${D}/same.exr --metric flip --fail 1e-3)
glint_diff_test(flip-option-without-flip 2 "--ppd is for --metric flip"
                ${D}/ref.exr ${D}/same.exr --ppd 40)
glint_diff_test(flip-exposure-ldr 2 "--exposure is for HDR-FLIP"
                ${D}/flip-a.png ${D}/flip-b.png --metric flip --exposure 0,1,2)
glint_diff_test(flip-exposure-bad 2 "--exposure takes START,STOP,COUNT"
                ${D}/ref.exr ${D}/same.exr --metric flip --exposure 0,1)
glint_diff_test(flip-exposure-order 2 "start must not exceed stop"
                ${D}/ref.exr ${D}/same.exr --metric flip --exposure 3,1,2)
glint_diff_test(flip-exposure-nan 2 "start and stop must be finite"
                ${D}/ref.exr ${D}/same.exr --metric flip --exposure nan,1,2)
glint_diff_test(flip-ppd-range 2 "--ppd must be in \\[1, 1000\\]"
                ${D}/ref.exr ${D}/same.exr --metric flip --ppd 0)
glint_diff_test(flip-threshold-range 2 "--fail-flip-mean is a FLIP error, in \\[0, 1\\]"
                ${D}/ref.exr ${D}/same.exr --metric flip --fail-flip-mean 2)
