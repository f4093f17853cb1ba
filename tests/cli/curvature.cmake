# glint curvature: summary, outputs, CGAL cross-check, and bad input (exit code 2, one line).
glint_cli_test(curvature-torus 0 "against the exact surface .*kappa_max median 0\\.0"
  curvature procedural:torus)
glint_cli_test(curvature-outputs 0 "picture: .*curvature_torus\\.png"
  curvature procedural:torus --exact --csv test-out/curvature_torus.csv
  --ply test-out/curvature_torus.ply --png test-out/curvature_torus.png --threads 2)
glint_cli_test(curvature-compare-cgal 0 "degree 4: [0-9.]+ s"
  curvature procedural:icosphere --compare cgal)
glint_cli_test(curvature-saddle-unsigned 0 "unsigned dihedral" curvature procedural:saddle --unsigned)
glint_cli_test(curvature-knot 0 "3200 vertices, 6400 triangles" curvature meshes/knot1.off)
glint_cli_test(curvature-missing-file 2 "^glint curvature: .*no-such-mesh\\.off"
  curvature no-such-mesh.off)
glint_cli_test(curvature-bad-radius 2 "--radius must be a positive length"
  curvature procedural:torus --radius -1)
glint_cli_test(curvature-bad-compare 2 "--compare takes 'cgal'"
  curvature procedural:torus --compare igl)
glint_cli_test(curvature-bad-procedural 2 "unknown procedural surface"
  curvature procedural:teapot)
glint_cli_test(curvature-no-mesh 2 "missing argument" curvature)
glint_cli_test(curvature-ply-not-ply 2 "--ply test-out/curvature.obj: the file is written as ply"
  curvature procedural:torus --ply test-out/curvature.obj)
glint_cli_test(curvature-solver-iterative 0 "signed dihedral, iterative eigensolver"
  curvature procedural:torus --solver iterative)
glint_cli_test(curvature-bad-solver 2 "--solver takes 'direct' or 'iterative'"
  curvature procedural:torus --solver jacobi)
# --json: the study's numbers (studies/error_vs_time/curvature.py), checked by tests/cli/curvature_json.sh.
add_test(NAME "cli: curvature-json-against-truth"
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/curvature_json.sh $<TARGET_FILE:glint>
                 ${CMAKE_BINARY_DIR}/test-out/curvature-json)
glint_cli_test(curvature-ball-exact 0 "exact ball, signed dihedral" curvature procedural:torus --ball exact)
glint_cli_test(curvature-bad-ball 2 "--ball takes 'paper' or 'exact'" curvature procedural:torus --ball round)
glint_cli_test(curvature-ball-contradiction 2 "--exact contradicts --ball paper"
  curvature procedural:torus --exact --ball paper)
glint_cli_test(curvature-bad-radii 2 "--param radii takes X,Y,Z"
  curvature procedural:ellipsoid --param radii=1,2)
glint_cli_test(curvature-bad-param 2 "--param takes NAME=VALUE"
  curvature procedural:torus --param girth=2)
glint_cli_test(curvature-param-not-number 2 "--param minor_radius needs a number"
  curvature procedural:torus --param minor_radius=thin)
glint_cli_test(curvature-param-out-of-range 2 "minor_radius"
  curvature procedural:torus --param minor_radius=2)
glint_cli_test(curvature-param-on-file 2 "--param applies to procedural:KIND meshes only"
  curvature meshes/knot1.off --param radius=2)
glint_cli_test(curvature-jet-degree-alone 2 "--jet-degree needs --compare cgal"
  curvature procedural:torus --jet-degree 2)
glint_cli_test(curvature-bad-margin 2 "--margin must be >= 0" curvature procedural:saddle --margin -1)
glint_cli_test(curvature-json-not-json 2 "--json test-out/curvature.txt: the file is written as json"
  curvature procedural:torus --json test-out/curvature.txt)
