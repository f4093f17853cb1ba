glint_cli_test(no-command 2 "usage: glint COMMAND")
glint_cli_test(unknown-command 2 "unknown command 'frobnicate'" frobnicate)
glint_cli_test(help 0 "commands:" --help)
