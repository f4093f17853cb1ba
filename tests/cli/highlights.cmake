# Highlights from the command line: --dump, coherence, and their bad input.
set(D ${PROJECT_SOURCE_DIR}/tests/data)
set(S ${PROJECT_SOURCE_DIR}/scenes)
set(T ${CMAKE_BINARY_DIR}/test-scratch/highlights)
file(MAKE_DIRECTORY ${T})
glint_cli_test(coherence-needs-frames 2 "--frames A:B is required" coherence ${S}/fig8_knot_rotating.json)
glint_cli_test(coherence-needs-two-frames 2 "at least two frames" coherence ${S}/fig8_knot_rotating.json --frames 3:3)
glint_cli_test(coherence-needs-highlights 2 "tiny.json: /highlights: missing" coherence ${D}/tiny.json --frames 0:1)
# Issue 26: coherence rendered 1001 frames of this 90-frame scene with exit 0 (render refuses).
glint_cli_test(coherence-frames-past-the-last 2 "--frames: frame 1000 is past the scene's last frame \\(90 frames, 0 to 89\\)" coherence ${S}/fig8_knot_rotating.json --frames 0:1000)
glint_cli_test(highlight-bad-threshold 2 "bad_threshold.json: /highlights/threshold: must be in" render ${D}/bad_threshold.json -o ${T}/x.exr)
glint_cli_test(highlight-light-override-needs-section 2 "/lights/0/highlight: a light's highlight needs" render ${D}/light_highlight_only.json -o ${T}/x.exr)
add_test(NAME "cli: render-dump-and-coherence"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/dump_and_coherence.sh $<TARGET_FILE:glint> ${D} ${T}/dump ${S})
glint_cli_test(bench-highlight-stages 0 "\"point_search\": [0-9]" bench ${S}/fig6_sphere_circle.json --frames 1 --threads 1 --size 64x64)
glint_cli_test(bench-highlight-counts 0 "\"highlight_fragments_shaded\": [1-9]" bench ${S}/fig6_sphere_circle.json --frames 1 --threads 1 --size 64x64)
