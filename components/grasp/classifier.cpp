#include "grasp/classifier.h"
