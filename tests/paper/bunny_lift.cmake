# Paper schedules (bunny, lift): in progress.
