// The test of a precondition of the package's public functions, as the
// build checks them (internal/precondition.h): a CGAL precondition failure
// where CGAL's preconditions are on (no NDEBUG, or CGAL_DEBUG: the build of
// test_lie_algebra), std::invalid_argument otherwise (release builds); the
// same message either way.
#ifndef CGAL_SYMMETRY_DETECTION_TEST_EXPECT_PRECONDITION_H
#define CGAL_SYMMETRY_DETECTION_TEST_EXPECT_PRECONDITION_H

#include <CGAL/assertions.h>
#include <CGAL/exceptions.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace sd_test {

// Expects f() to violate a precondition whose message starts with `message`.
template <class F>
void expect_precondition(F f, const std::string& message)
{
  const auto starts_with = [&](const std::string& text) { return text.compare(0, message.size(), message) == 0; };
  try {
    f();
    ADD_FAILURE() << "no precondition violated; expected: " << message;
  } catch(const CGAL::Precondition_exception& e) {
    EXPECT_TRUE(CGAL_PRECONDITIONS_ENABLED) << "a CGAL precondition failure while they are off";
    EXPECT_TRUE(starts_with(e.message())) << e.message() << "\nexpected: " << message;
  } catch(const std::invalid_argument& e) {
    EXPECT_FALSE(CGAL_PRECONDITIONS_ENABLED) << "std::invalid_argument where CGAL's precondition should fail";
    EXPECT_TRUE(starts_with(e.what())) << e.what() << "\nexpected: " << message;
  }
}

} // namespace sd_test

#endif
