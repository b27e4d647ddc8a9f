#include <gtest/gtest.h>
#include "io/model_reader.hpp"
TEST(ModelReader, Stub) {}
