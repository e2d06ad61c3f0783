# physics/contact/: the fender-on-tube contact laws as pure functions (issue 6).
add_library(ctvsim_contact STATIC
  stick_slip.cpp
  coulomb_limit.cpp
  fender_law.cpp
)
target_link_libraries(ctvsim_contact PUBLIC Eigen3::Eigen)
