# The LAMMPS-free VEPD contact-law core (issue 3).
add_library(vepd_core STATIC
  params.cpp
  param_file.cpp
  bond_law.cpp
  contact.cpp
  bond_list.cpp
  stability.cpp)
target_include_directories(vepd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(vepd_core PUBLIC cxx_std_17)
target_link_libraries(vepd_core PRIVATE Eigen3::Eigen)    # stability.cpp
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(vepd_core PRIVATE -Wall -Wextra -Wpedantic)
  # sqrt and friends without errno (nothing reads it): no branch around each sqrt (issue
  # 18); the results are the same to the bit.  PUBLIC: the adapters inline the kernels too
  target_compile_options(vepd_core PUBLIC -fno-math-errno)
endif()
