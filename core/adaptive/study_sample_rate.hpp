// The sample rate every adaptive filter of the study runs at.
#pragma once

namespace avcosim::adaptive {

// Hz: the study's identification and control (Annex B and C) all run at 1600 Hz.
inline constexpr double studySampleRate = 1600.0;

}  // namespace avcosim::adaptive
