// placeholder: camera controls (in progress)
