// The master's studies include this name for the study's sample rate; it now lives in
// study_sample_rate.hpp (what concerns the units moved to fmu_controllers/adaptive_common).
#pragma once

#include "adaptive/study_sample_rate.hpp"
