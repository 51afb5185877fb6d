#include "mapfkc/format/file_io.hpp"
#include "test_support.hpp"

using namespace mapfkc;
using mapfkc::test::expect_input_error;
using mapfkc::test::ScratchDir;

TEST_CASE("an atomic write leaves exactly the target and no temporary file") {
  ScratchDir dir;
  write_text_file_atomic(dir / "out.json", "hello\n");
  CHECK(read_text_file(dir / "out.json") == "hello\n");
  write_text_file_atomic(dir / "out.json", "again\n");
  CHECK(read_text_file(dir / "out.json") == "again\n");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  CHECK(files == 1);
}

TEST_CASE("writing into a folder that does not exist is an InputError naming the path") {
  ScratchDir dir;
  expect_input_error([&] { write_text_file_atomic(dir / "missing" / "out.json", "x"); },
                     "does not exist");
  CHECK_FALSE(std::filesystem::exists(dir / "missing"));
}

TEST_CASE("a temporary output that is not committed leaves nothing behind") {
  ScratchDir dir;
  {
    TemporaryOutput out(dir / "video.mp4");
    CHECK(out.path().extension() == ".mp4");
    mapfkc::test::write_file(out.path(), "partial");
  }
  CHECK(std::filesystem::is_empty(dir.path()));
}

TEST_CASE("reading a directory or a missing file is an InputError") {
  ScratchDir dir;
  expect_input_error([&] { read_text_file(dir.path()); }, "is a directory");
  expect_input_error([&] { read_text_file(dir / "nope.json"); }, "nope.json: cannot open file");
}
