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
