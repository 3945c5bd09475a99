from server.cli_serve import main

raise SystemExit(main())
