// placeholder: the skinned hand (in progress)
