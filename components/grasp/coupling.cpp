#include "grasp/coupling.h"
