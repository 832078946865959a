// core/error.h: the error model, each error naming its subject.
#include "texkit/core/error.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Error, MessageNamesItsSubject) {
    EXPECT_EQ(Error("in.png", "is empty").message(), "in.png: is empty");
    EXPECT_EQ(Error("", "no subject").message(), "no subject");
    const UsageError u("-o", "no output named");
    const Error& as_error = u;  // a usage error is an Error (exit 2 rather than 1)
    EXPECT_EQ(as_error.subject(), "-o");
}
