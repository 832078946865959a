// sys/files.h: names, folders and extensions.
#include "texkit/sys/files.h"

#include <gtest/gtest.h>

using namespace texkit;

TEST(Files, FolderOfIsDirname) {
    EXPECT_EQ(folder_of("a.png"), ".");
    EXPECT_EQ(folder_of("/a.png"), "/");
    EXPECT_EQ(folder_of("dir/a.png"), "dir");
    EXPECT_EQ(folder_of("/x/y/z.exr"), "/x/y");
}

TEST(Files, FolderPrefixIsWhatARelativeNameJoins) {
    EXPECT_EQ(folder_prefix("scene.json"), "");
    EXPECT_EQ(folder_prefix("scenes/scene.json"), "scenes/");
    EXPECT_EQ(folder_prefix("/abs/model.obj"), "/abs/");
    EXPECT_EQ(folder_prefix("scenes/scene.json") + "bricks.tx", "scenes/bricks.tx");
}

TEST(Files, Extensions) {
    EXPECT_EQ(extension_of("a/b.c/name.TX"), "tx");
    EXPECT_EQ(extension_of("a/b.c/name"), "");
    EXPECT_TRUE(has_extension("x.Exr", {"exr", "tif"}));
    EXPECT_FALSE(has_extension("x.exr.png", {"exr"}));
}
