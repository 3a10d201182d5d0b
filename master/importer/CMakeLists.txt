# Loading FMI 2.0 and FMI 3.0 Co-Simulation FMUs: unzip, parse the model description, dlopen, typed calls.
add_library(avcosim_importer STATIC archive.cpp fmu.cpp instance.cpp model_description.cpp unit_call.cpp)
target_link_libraries(avcosim_importer PUBLIC avcosim_fmi_abi PRIVATE tinyxml2::tinyxml2 avcosim_libzip ${CMAKE_DL_LIBS} Threads::Threads)
