"""``python -m echoagent.training.align report|pairs ...``"""

from echoagent.training.align.report import main

raise SystemExit(main())
