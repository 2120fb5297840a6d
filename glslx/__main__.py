from .startup import main

raise SystemExit(main())
