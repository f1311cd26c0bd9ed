#include "core/sensors/camera_source.h"
