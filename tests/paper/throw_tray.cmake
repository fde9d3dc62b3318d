# Paper schedules (throw, tray): in progress.
