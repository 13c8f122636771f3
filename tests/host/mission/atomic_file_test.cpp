// write_file_atomically: the whole content or nothing, and no temporary left behind either way.
#include "srpctl/mission/atomic_file.hpp"

#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <system_error>

#include "test_support.hpp"

namespace srpctl::mission::test {
namespace {

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::size_t entries_in(const std::filesystem::path& directory) {
  return static_cast<std::size_t>(
      std::distance(std::filesystem::directory_iterator(directory), std::filesystem::directory_iterator()));
}

TEST_CASE("an atomic write creates the file with exactly the bytes and nothing else", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "gains.hpp";
  const std::string bytes("line 1\nline 2 with a NUL \0 inside\n", 33);
  write_file_atomically(file, bytes);
  CHECK(read_all(file) == bytes);
  CHECK(entries_in(scratch.path()) == 1);
}

TEST_CASE("an atomic write replaces an existing file", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "design.json";
  write_text(file, "old content that is longer than the new one");
  write_file_atomically(file, "{}");
  CHECK(read_all(file) == "{}");
  CHECK(entries_in(scratch.path()) == 1);
}

TEST_CASE("an atomic write of 8 MiB round-trips", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "big.csv";
  std::string bytes(8u << 20, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>('a' + (i * 7919u) % 26u);
  write_file_atomically(file, bytes);
  CHECK(read_all(file) == bytes);
}

TEST_CASE("an atomic write of produced chunks writes them in order", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "rows.csv";
  write_file_atomically(file, [](const ByteSink& sink) {
    sink("t_s\n");
    sink("");
    for (int k = 0; k < 3; ++k) sink(std::to_string(k) + "\n");
  });
  CHECK(read_all(file) == "t_s\n0\n1\n2\n");
  CHECK(entries_in(scratch.path()) == 1);
}

TEST_CASE("a producer that throws leaves the old file and no temporary", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "rows.csv";
  write_text(file, "old");
  CHECK_THROWS_AS(write_file_atomically(file,
                                        [](const ByteSink& sink) {
                                          sink("half a file");
                                          throw std::runtime_error("formatting failed");
                                        }),
                  std::runtime_error);
  CHECK(read_all(file) == "old");
  CHECK(entries_in(scratch.path()) == 1);
}

TEST_CASE("an empty atomic write makes an empty file", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "empty";
  write_file_atomically(file, "");
  CHECK(std::filesystem::file_size(file) == 0);
}

TEST_CASE("an atomic write into a missing directory throws and creates nothing", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "absent" / "gains.hpp";
  CHECK_THROWS_AS(write_file_atomically(file, "x"), std::system_error);
  CHECK(entries_in(scratch.path()) == 0);
}

TEST_CASE("a failed rename (target is a directory) throws and leaves no temporary", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path target = scratch.path() / "out";
  std::filesystem::create_directory(target);
  write_text(target / "keep", "kept");
  try {
    write_file_atomically(target, "x");
    FAIL("expected std::system_error");
  } catch (const std::system_error& error) {
    CHECK(std::string(error.what()).find("cannot rename") != std::string::npos);
  }
  CHECK(entries_in(scratch.path()) == 1);  // only the directory, no temporary next to it
  CHECK(std::filesystem::is_directory(target));
  CHECK(read_all(target / "keep") == "kept");
}

TEST_CASE("an atomic write refuses a path without a file name", "[mission]") {
  ScratchDirectory scratch;
  CHECK_THROWS_AS(write_file_atomically(scratch.path() / "dir/", "x"), std::system_error);
  CHECK_THROWS_AS(write_file_atomically("", "x"), std::system_error);
  CHECK(entries_in(scratch.path()) == 0);
}

TEST_CASE("an atomically written file has mode 0666 minus the umask", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "mode";
  const mode_t previous = ::umask(027);
  write_file_atomically(file, "x");
  ::umask(previous);
  struct stat status {};
  REQUIRE(::stat(file.c_str(), &status) == 0);
  CHECK((status.st_mode & 0777) == 0640);
}

}  // namespace
}  // namespace srpctl::mission::test
