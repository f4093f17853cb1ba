# glint render / bench: usage errors and bad input exit 2 with one line naming the place.
set(D ${PROJECT_SOURCE_DIR}/tests/data)
set(T ${CMAKE_BINARY_DIR}/test-scratch/render)
file(MAKE_DIRECTORY ${T})
glint_cli_test(render-help 0 "usage: glint render SCENE" render --help)
glint_cli_test(render-no-output 2 "-o OUT.exr is required" render ${D}/tiny.json)
glint_cli_test(render-output-not-exr 2 "-o .*/x.png: the file is written as exr, so its name must end in .exr" render ${D}/tiny.json -o ${T}/x.png)
glint_cli_test(render-png-not-png 2 "--png .*/x.exr: the file is written as png, so its name must end in .png" render ${D}/tiny.json -o ${T}/y.exr --png ${T}/x.exr)
glint_cli_test(render-output-upper-case-exr 0 "-> .*/upper_0000.EXR" render ${D}/tiny.json -o ${T}/upper_%04d.EXR --frames 0:0)
glint_cli_test(render-unknown-option 2 "unknown option '--fast'" render ${D}/tiny.json -o ${T}/x.exr --fast)
glint_cli_test(render-bad-size 2 "--size: expected WxH" render ${D}/tiny.json -o ${T}/x.exr --size 12by4)
glint_cli_test(render-bad-threads 2 "--threads must be an integer" render ${D}/tiny.json -o ${T}/x.exr --threads zero)
glint_cli_test(render-missing-scene 2 "no_such_scene.json: no such file" render ${D}/no_such_scene.json -o ${T}/x.exr)
glint_cli_test(render-unknown-key 2 "unknown_key.json: /lights/0/colour: unknown key \\(did you mean \"color\"\\?\\)" render ${D}/unknown_key.json -o ${T}/x.exr)
glint_cli_test(render-truncated-json 2 "truncated.json: line [0-9]+: invalid JSON" render ${D}/truncated.json -o ${T}/x.exr)
glint_cli_test(render-missing-mesh 2 "no_such_mesh.off" render ${D}/missing_mesh.json -o ${T}/x.exr)
glint_cli_test(render-nan-mesh 2 "nan_vertex.off: vertex 1: coordinate is NaN" render ${D}/nan_mesh.json -o ${T}/x.exr)
glint_cli_test(render-bad-index 2 "bad_index.off: face 0: vertex index 9 out of range" render ${D}/bad_index.json -o ${T}/x.exr)
glint_cli_test(render-garbage-mesh 2 "garbage.off" render ${D}/garbage_mesh.json -o ${T}/x.exr)
glint_cli_test(render-bad-procedural 2 "bad_procedural.json: /mesh: " render ${D}/bad_procedural.json -o ${T}/x.exr)
glint_cli_test(render-unknown-aov 2 "unknown AOV" render ${D}/tiny.json -o ${T}/x.exr --aov Q)
glint_cli_test(render-frames-needs-pattern 2 "%d-style pattern" render ${D}/tiny.json -o ${T}/x.exr --frames 0:0)
glint_cli_test(render-ok 0 "^" render ${D}/tiny.json -o ${T}/ok.exr --png ${T}/ok.png --aov Z,N)
glint_cli_test(bench-ok 0 "\"frame_ms\": [0-9]" bench ${D}/tiny.json --frames 2 --threads 2)
glint_cli_test(bench-reports-draw 0 "\"draw_ms\": [0-9]" bench ${D}/tiny.json --frames 2 --threads 2)
# --pool-timing: the pool's runs' wall time and tails a frame, from its probe (PoolTrace::times):
# the 128 x 128 sphere's five pooled runs a frame take time.
glint_cli_test(bench-pool-timing 0 "\"pool_wall_ms\": (0\\.0*[1-9]|[1-9])" bench ${PROJECT_SOURCE_DIR}/scenes/table_sphere.json --size 128x128 --frames 3 --threads 2 --pool-timing)
glint_cli_test(bench-bad-frames 2 "--frames must be an integer" bench ${D}/tiny.json --frames -3)

# A failed run never replaces a good file: render a good image, then fail on bad input to
# the same path, and require the file unchanged and no temporary left behind.
add_test(NAME "cli: render-failure-keeps-output"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/keeps_output.sh $<TARGET_FILE:glint> ${D} ${T}/keep)

# Bit-identical output for any thread count, on several scenes (pixel data compared exactly
# with glint diff --fail 0: EXR headers carry a timestamp, so files are not compared bytewise).
foreach(scene tiny.json)
  add_test(NAME "cli: determinism ${scene}"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/determinism.sh $<TARGET_FILE:glint> ${D}/${scene} ${T}/det-${scene})
endforeach()
foreach(scene sphere_phong knot_gouraud torus_cartoon)
  add_test(NAME "cli: determinism ${scene}"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/determinism.sh $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR}/scenes/${scene}.json ${T}/det-${scene})
endforeach()
glint_cli_test(bench-counts-without-highlights 0 "\"highlight_fragments_shaded\": 0" bench ${D}/tiny.json --frames 2 --threads 2)
glint_cli_test(bench-reports-isa 0 "\"vector_isa\": \"(avx2|sse2)\"" bench ${D}/tiny.json --frames 1 --threads 1)
glint_cli_test(bench-isa-sse2 0 "\"vector_isa\": \"sse2\"" bench ${D}/tiny.json --frames 1 --threads 1 --isa sse2)
glint_cli_test(bench-bad-isa 2 "--isa takes 'auto' or 'sse2'" bench ${D}/tiny.json --isa avx512)
# Finite scene values whose products overflow float: bad input (exit 2) naming the scene file
# and the first infinite pixel, the same on both paths, and no file is written.
glint_cli_test(render-nonfinite-tiled 2 "overflow.json: pixel \\(95, 28\\) channel R: the value is infinite" render ${D}/overflow.json -o ${T}/overflow.exr)
glint_cli_test(render-nonfinite-full 2 "overflow.json: pixel \\(95, 28\\) channel R: the value is infinite" render ${D}/overflow.json -o ${T}/overflow.exr --aov Z)
# A colour beyond float's range (finite in JSON, infinite as float) is refused at load.
glint_cli_test(render-colour-beyond-float 2 "colour_beyond_float.json: /image/background/0: expected a number within float's range" render ${D}/colour_beyond_float.json -o ${T}/beyond.exr)

