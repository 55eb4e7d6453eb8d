file(GLOB SAS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sas_core ${SAS_CORE_SOURCES})
add_library(sas::core ALIAS sas_core)
target_include_directories(sas_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sas_core PUBLIC Eigen3::Eigen PRIVATE sas_warnings)
# glibc's vector maths (sas/core/vector_math.h); without it std::exp serves.
# Its AVX2 lanes are a unit of their own, compiled for AVX2 and kept out of the unity build so
# that nothing else is; without libmvec that unit is empty and std::exp serves.
find_library(SAS_LIBMVEC mvec)
set(SAS_CORE_AVX2 ${CMAKE_CURRENT_SOURCE_DIR}/src/vector_math_avx2.cpp)
if(SAS_LIBMVEC AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_definitions(sas_core PRIVATE SAS_HAVE_LIBMVEC)
  target_link_libraries(sas_core PRIVATE ${SAS_LIBMVEC})
  set_source_files_properties(${SAS_CORE_AVX2} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma"
                                                          SKIP_UNITY_BUILD_INCLUSION ON)
else()
  set_source_files_properties(${SAS_CORE_AVX2} PROPERTIES HEADER_FILE_ONLY ON)
endif()
