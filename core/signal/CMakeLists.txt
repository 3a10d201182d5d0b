# Signal generators and metrics, FMI-free: noise, multisine, Welch PSD, rms/variance/attenuation.
find_path(FFTW3_INCLUDE_DIR fftw3.h)
find_library(FFTW3_LIB fftw3)
if(NOT FFTW3_INCLUDE_DIR OR NOT FFTW3_LIB)
  message(FATAL_ERROR "FFTW3 not found (needed by core/signal for the Welch PSD): install the "
                      "Debian package 'libfftw3-dev' (or run scripts/install-deps.sh)")
endif()

add_library(avcosim_signal STATIC
  gaussian_noise.cpp
  coloured_noise.cpp
  multisine.cpp
  number_list.cpp
  metrics.cpp
  welch_psd.cpp)
target_include_directories(avcosim_signal PRIVATE ${FFTW3_INCLUDE_DIR})
target_link_libraries(avcosim_signal PRIVATE ${FFTW3_LIB})
