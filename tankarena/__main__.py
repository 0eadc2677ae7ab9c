from tankarena.cli import main

main()
