ctvsim_add_doctest(test_contact SOURCES stick_slip_test.cpp coulomb_limit_test.cpp fender_law_test.cpp forced_stick_slip_reference_test.cpp
                   LIBS ctvsim_contact ctvsim_test_support TIMEOUT 60)
