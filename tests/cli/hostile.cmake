# Hostile input and hard limits (issue 18): each reproduction of the issue, refused with
# the right exit code and one line naming the file and the place, before any work.
set(D ${PROJECT_SOURCE_DIR}/tests/data)
set(S ${PROJECT_SOURCE_DIR}/scenes)
set(T ${CMAKE_BINARY_DIR}/test-scratch/hostile)
file(MAKE_DIRECTORY ${T})

# Memory: known before it is allocated, refused over the budget with exit 2.
glint_cli_test(hostile-memory-16k-aovs 2 "glint render: this run needs about 11.1 GiB .*over the memory budget of 4.0 GiB \\(--max-memory\\)"
  render ${S}/fig6_sphere_circle.json -o ${T}/x.exr --size 16384x16384 --aov Z,N,mask,highlight --threads 64 --max-memory 4G)
add_test(NAME "cli: hostile-memory-default-budget"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/default_budget.sh $<TARGET_FILE:glint>
                 ${S}/fig6_sphere_circle.json ${T}/x.exr)
set_tests_properties("cli: hostile-memory-default-budget" PROPERTIES SKIP_RETURN_CODE 77)
glint_cli_test(hostile-memory-bad-option 2 "--max-memory: expected a size such as 512M or 8G, got '12Q'"
  render ${D}/tiny.json -o ${T}/x.exr --max-memory 12Q)
glint_cli_test(hostile-memory-within 0 "^" render ${D}/tiny.json -o ${T}/small.exr --max-memory 512M)

# Non-regular inputs: refused at the open, never read.
glint_cli_test(hostile-scene-dev-zero 2 "glint render: /dev/zero: not a regular file \\(a character device\\)"
  render /dev/zero -o ${T}/x.exr)
glint_cli_test(hostile-scene-directory 2 "hostile: is a directory, not a regular file" render ${T} -o ${T}/x.exr)
glint_cli_test(hostile-diff-dev-zero 4 "/dev/zero: .*not a regular file" diff /dev/zero $SOURCE/golden/sphere_phong/image.exr)
add_test(NAME "cli: hostile-fifo-inputs"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/hostile_fifo.sh $<TARGET_FILE:glint> ${D} ${T}/fifo)

# Scene values: exit 2 naming the file and the place.
glint_cli_test(hostile-fov-1e999 2 "fov_1e999.json: line 1: number 1e999 is beyond double's range"
  render ${D}/fov_1e999.json -o ${T}/x.exr)
glint_cli_test(hostile-light-direction-1e308 2 "light_direction_1e308.json: /lights/0/direction/0: must be within \\[-1e12, 1e12\\]"
  render ${D}/light_direction_1e308.json -o ${T}/x.exr)
glint_cli_test(hostile-point-light-1e308 2 "point_light_1e308.json: /lights/0/position/0: must be within \\[-1e12, 1e12\\]"
  render ${D}/point_light_1e308.json -o ${T}/x.exr)
glint_cli_test(hostile-camera-1e308 2 "camera_1e308.json: /camera/position/0: must be within \\[-1e12, 1e12\\], got 1e\\+308$"
  render ${D}/camera_1e308.json -o ${T}/x.exr)
glint_cli_test(hostile-near-far 2 "near_far_extreme.json: /camera/far: far / near must be at most 1e9"
  render ${D}/near_far_extreme.json -o ${T}/x.exr --aov Z)
glint_cli_test(hostile-duplicate-key 2 "duplicate_key.json: /image: duplicate key"
  render ${D}/duplicate_key.json -o ${T}/x.exr)
glint_cli_test(hostile-nul-byte 2 "nul_byte.json: line 1: NUL byte at offset 111"
  render ${D}/nul_byte.json -o ${T}/x.exr)
glint_cli_test(hostile-nul-in-key 2 "nul_in_key.json: /material/sh\\\\x00ading: unknown key \\(did you mean \"shading\"\\?\\)$"
  render ${D}/nul_in_key.json -o ${T}/x.exr)
add_test(NAME "cli: hostile-huge-value-capped"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/hostile_huge_value.sh $<TARGET_FILE:glint> ${T}/huge)

# Command-line values.
glint_cli_test(hostile-aov-twice 2 "glint render: --aov: Z given twice" render ${D}/tiny.json -o ${T}/x.exr --aov Z,Z)
glint_cli_test(hostile-frame-past-end 2 "--frame: frame 90 is past the scene's last frame \\(90 frames, 0 to 89\\)"
  render ${D}/rotating_sphere.json -o ${T}/x.exr --frame 90)
glint_cli_test(hostile-frames-past-end 2 "--frames: frame 95 is past the scene's last frame"
  render ${D}/rotating_sphere.json -o ${T}/x_%d.exr --frames 88:95)
glint_cli_test(hostile-frame-width 2 "-o: field width over 255" render ${D}/tiny.json -o ${T}/f_%0999d.exr --frames 0:0)
glint_cli_test(hostile-output-is-scene 2 "-o would overwrite the scene .*scene_named.exr"
  render ${T}/../hostile-scene/scene_named.exr -o ${T}/../hostile-scene/scene_named.exr)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-scratch/hostile-scene)
file(COPY_FILE ${D}/tiny.json ${CMAKE_BINARY_DIR}/test-scratch/hostile-scene/scene_named.exr)
glint_cli_test(golden-only-empty 2 "glint golden: --only: no scene name given"
  golden check --only , --scenes $SOURCE/scenes --golden $SOURCE/golden)
glint_cli_test(golden-shard-empty 2 "--shard 100/100 selects no scene \\(of [0-9]+\\)"
  golden check --shard 100/100 --scenes $SOURCE/scenes --golden $SOURCE/golden)
add_test(NAME "cli: hostile-psnr-at-float-max"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/hostile_psnr.sh $<TARGET_FILE:glint> ${D} ${T}/psnr)

# Outputs: all of a run or none; frame names whole and distinct; no input overwritten.
add_test(NAME "cli: hostile-outputs"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/hostile_outputs.sh $<TARGET_FILE:glint> ${D} ${T}/outputs)
add_test(NAME "cli: golden-stale-temporaries"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/golden_temporaries.sh $<TARGET_FILE:glint> ${PROJECT_SOURCE_DIR} ${T}/golden)
# Label measures-memory: it compares the peak resident set with glint's estimate, and under
# ASan that set holds the shadow and the quarantine, which are not the program's memory;
# tools/test.sh --sanitize excludes the label and says so.
# Issue 26: within 25 % of the peak RSS on every kind of input that grows a run (image, a
# procedural and a file mesh, highlights, a scene's JSON, a port's documents).
add_test(NAME "cli: hostile-memory-estimate-within-25-percent-of-rss"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/memory_estimate.sh $<TARGET_FILE:glint>
                 ${PROJECT_SOURCE_DIR} ${T}/estimate)
set_tests_properties("cli: hostile-memory-estimate-within-25-percent-of-rss" PROPERTIES
                     LABELS measures-memory TIMEOUT 300)
glint_cli_test(hostile-bench-memory 2 "glint bench: this run needs about" bench ${D}/samples8_16k.json --frames 1 --max-memory 1G)
# Within the memory budget but over the rasterizer's largest target (16384 a side) once
# supersampled: bad input, refused before the frame allocates anything.
glint_cli_test(hostile-samples-over-target 2 "samples8_16k.json: image.samples: 16384 x 16384 pixels at 8 x 8 samples: the supersampled target exceeds 16384 a side"
  render ${D}/samples8_16k.json -o ${T}/x.exr --max-memory 64G)

# Every JSON input through the one reader with limits (issue 26): FIFOs, deep nesting,
# numbers beyond double, directories, duplicate keys and NUL bytes, in diff, port check,
# golden check and scenes.
add_test(NAME "cli: hostile-json-inputs"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/hostile_json.sh $<TARGET_FILE:glint>
                 ${PROJECT_SOURCE_DIR} ${T}/json)

# Files a failed run must not touch (issue 26): an unreplaceable target, a long name, signals
# during a range of frames, the JUnit verdict last. Threads that cannot start: never a hang.
add_test(NAME "cli: hostile-commit-all-or-nothing"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/hostile_commit.sh $<TARGET_FILE:glint>
                 ${PROJECT_SOURCE_DIR} ${T}/commit)
set_tests_properties("cli: hostile-commit-all-or-nothing" PROPERTIES TIMEOUT 300)
add_test(NAME "cli: hostile-thread-limits"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/thread_limits.sh $<TARGET_FILE:glint>
                 ${PROJECT_SOURCE_DIR} ${T}/threads)
if(GLINT_SANITIZE)
  set_tests_properties("cli: hostile-thread-limits" PROPERTIES ENVIRONMENT GLINT_SANITIZE=1)
else()
  # The default budget reads RLIMIT_AS (ASan's shadow cannot live under one).
  # At e223b93: std::bad_alloc, exit 1.
  add_test(NAME "cli: hostile-memory-address-space"
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 2
                   "over the memory budget of 2.8 GiB \\(3/4 of the address-space limit RLIMIT_AS"
                   prlimit --as=4000000000 $<TARGET_FILE:glint> render ${D}/tiny.json
                   -o ${T}/as.exr --size 16384x16384 --threads 1)
  set_tests_properties("cli: hostile-memory-address-space" PROPERTIES ENVIRONMENT "SOURCE=${PROJECT_SOURCE_DIR}")
endif()

# The mesh's memory is known from its counts before it is built (issue 26): a 140-byte scene
# of a 4096 x 4096 sphere took 3.2 GB whatever --max-memory said; an icosphere of the allowed
# 10 subdivisions with highlights ended in std::bad_alloc naming nothing. A 2 GB sparse .off
# is refused from its first line.
glint_cli_test(hostile-memory-sphere-4096 2 "glint render: this run needs about 3\\.[0-9] GiB .*geometry 3\\.[0-9] GiB for a mesh of 16773122 vertices and 33546240 triangles\\), over the memory budget of 512\\.0 MiB \\(--max-memory\\)"
  render ${D}/sphere_4096.json -o ${T}/x.exr --max-memory 512M --threads 2)
glint_cli_test(hostile-memory-icosphere-10-highlights 2 "geometry [0-9.]+ GiB for a mesh of 10485762 vertices and 20971520 triangles with highlights\\), over the memory budget of 4\\.0 GiB"
  render ${D}/icosphere_10_highlights.json -o ${T}/x.exr --max-memory 4G --threads 2)
add_test(NAME "cli: hostile-mesh-sparse-file"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/hostile_sparse.sh $<TARGET_FILE:glint> ${T}/sparse)
file(MAKE_DIRECTORY ${T}/big-scenes)
file(COPY_FILE ${D}/sphere_4096.json ${T}/big-scenes/sphere_4096.json)
glint_cli_test(hostile-memory-golden-check 2 "glint golden: this run needs about 3\\.[0-9] GiB .*for a mesh of 16773122 vertices"
  golden check --scenes ${T}/big-scenes --golden ${PROJECT_SOURCE_DIR}/golden --max-memory 512M)
