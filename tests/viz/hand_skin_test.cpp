// placeholder (in progress)
