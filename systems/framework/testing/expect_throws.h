#pragma once

#include <string>

#include <gtest/gtest.h>

/// Expects `statement` to throw `exception_type` whose what() contains `substring`; the failure
/// message shows the actual text. Error messages are part of the API: pin the important words.
#define TRACEPICK_EXPECT_THROWS_MESSAGE(statement, exception_type, substring)                        \
  do {                                                                                              \
    bool tracepick_threw = false;                                                                   \
    try {                                                                                           \
      statement;                                                                                    \
    } catch (const exception_type& tracepick_error) {                                               \
      tracepick_threw = true;                                                                       \
      EXPECT_NE(std::string(tracepick_error.what()).find(substring), std::string::npos)            \
          << "message: " << tracepick_error.what() << "\n  expected to contain: " << (substring); \
    }                                                                                               \
    EXPECT_TRUE(tracepick_threw) << #statement " did not throw " #exception_type;                   \
  } while (false)
