glint_cli_test(no-command 2 "usage: glint COMMAND")
glint_cli_test(unknown-command 2 "unknown command 'frobnicate'" frobnicate)
glint_cli_test(help 0 "commands:" --help)
# glint --version: version, commit, build, compiler, then the libraries' versions.
glint_cli_test(version 0 "^glint [0-9]+\\.[0-9]+ \\(commit ([0-9a-f]{12}(-dirty)?|unknown), [A-Za-z]+, (GCC|clang) "
               --version)
glint_cli_test(version-libraries 0 "^libraries: CGAL 5\\.[0-9.]+, Eigen 3\\.[0-9.]+, OpenEXR 3\\.[0-9.]+, .*libpng 1\\.6\\.[0-9]+, nlohmann_json 3\\.[0-9.]+, zlib 1\\.[0-9.]+$"
               --version)
