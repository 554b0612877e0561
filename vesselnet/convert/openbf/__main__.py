from .mapping import _main

raise SystemExit(_main())
