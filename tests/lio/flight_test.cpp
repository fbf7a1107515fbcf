#include <gtest/gtest.h>
TEST(LioPlaceholder, Nothing) {}
