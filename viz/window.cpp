// placeholder: the GLFW window (in progress)
