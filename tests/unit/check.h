#pragma once

/**
 * @file
 * @brief A minimal check harness for the test programs: each CHECK counts,
 * a failing one prints where and why, and finish() returns the exit status
 * ctest reads.
 */

#include <cmath>
#include <iostream>
#include <string>

namespace test
{
  inline unsigned int passed = 0, failed = 0;

  inline void record(const bool ok, const std::string &what, const char *file,
                     const int line)
  {
    if (ok)
      ++passed;
    else
      {
        ++failed;
        std::cout << file << ":" << line << ": FAILED: " << what << std::endl;
      }
  }

  inline int finish()
  {
    std::cout << passed << " passed, " << failed << " failed" << std::endl;
    return failed == 0 ? 0 : 1;
  }
} // namespace test

#define CHECK(condition) test::record((condition), #condition, __FILE__, __LINE__)

/** |a - b| <= tol, printing both values when it fails. */
#define CHECK_CLOSE(a, b, tol)                                                   \
  do                                                                             \
    {                                                                            \
      const double check_a_ = (a), check_b_ = (b), check_t_ = (tol);             \
      test::record(std::abs(check_a_ - check_b_) <= check_t_,                    \
                   std::string(#a " = ") + std::to_string(check_a_) +            \
                     " vs " #b " = " + std::to_string(check_b_) +                \
                     " (tolerance " + std::to_string(check_t_) + ")",            \
                   __FILE__, __LINE__);                                          \
    }                                                                            \
  while (false)
