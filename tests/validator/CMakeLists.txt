mapfkc_test(test_validator
  SOURCES test_polynomial.cpp test_contact.cpp test_obstacles.cpp test_validator.cpp
  LIBS mapfkc::validator)
