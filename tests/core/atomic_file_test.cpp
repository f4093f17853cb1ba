// Output files (core/atomic_file.h): temporaries hidden and not ending in the extension,
// errors naming the output, and a run's outputs committed together or not at all.
#include <doctest/doctest.h>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "glint/core/atomic_file.h"

namespace fs = std::filesystem;
using namespace glint;

namespace {

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("glint_atomic_" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int temporaries_in(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += is_glint_temporary(e.path());
  return n;
}

}  // namespace

TEST_CASE("atomic_file: a temporary is hidden and does not end in the output's extension") {
  const fs::path t = temporary_path_for("dir/out.exr");
  CHECK(t.parent_path() == "dir");
  CHECK(t.filename().string().front() == '.');
  CHECK(t.extension() != ".exr");
  CHECK(t.filename().string().find(".exr") != std::string::npos);  // still says whose it is
  CHECK(is_glint_temporary(t));
  CHECK_FALSE(is_glint_temporary("dir/out.exr"));
  CHECK_FALSE(is_glint_temporary("dir/.hidden.exr"));
  CHECK(temporary_path_for("dir/out.exr") != t);  // unique within the process
}

TEST_CASE("atomic_file: a writer's error names the output, not the temporary") {
  Scratch s;
  const fs::path out = s.dir / "out.png";
  std::string what;
  try {
    write_atomically(out, [](const fs::path& temp) {
      std::ofstream(temp) << "partial";
      throw std::runtime_error(temp.string() + ": cannot write png: disk full");
    });
  } catch (const std::exception& e) {
    what = e.what();
  }
  CHECK(what == out.string() + ": cannot write png: disk full");
  CHECK_FALSE(fs::exists(out));
  CHECK(temporaries_in(s.dir) == 0);
}

TEST_CASE("atomic_file: a transaction commits all its outputs or none") {
  Scratch s;
  const fs::path a = s.dir / "a.exr", b = s.dir / "b.png";
  write_text_atomically(a, "old a");
  write_text_atomically(b, "old b");

  SUBCASE("committed: every output replaced") {
    OutputTransaction t;
    t.stage_text(a, "new a");
    t.stage_text(b, "new b");
    CHECK(read(a) == "old a");  // nothing replaced before commit
    CHECK(temporaries_in(s.dir) == 2);
    t.commit();
    CHECK(read(a) == "new a");
    CHECK(read(b) == "new b");
    CHECK(temporaries_in(s.dir) == 0);
  }
  SUBCASE("abandoned (a later failure): none replaced, temporaries removed") {
    {
      OutputTransaction t;
      t.stage_text(a, "new a");
      CHECK_THROWS(t.stage(b, [](const fs::path&) { throw std::runtime_error("render failed"); }));
    }
    CHECK(read(a) == "old a");
    CHECK(read(b) == "old b");
    CHECK(temporaries_in(s.dir) == 0);
  }
  SUBCASE("a target that is a directory: refused before the first rename") {
    const fs::path dir_target = s.dir / "c.exr";
    fs::create_directories(dir_target);
    {
      OutputTransaction t;
      t.stage_text(a, "new a");
      t.stage_text(dir_target, "new c");
      CHECK_THROWS_WITH(t.commit(), doctest::Contains("c.exr: is a directory"));
    }
    CHECK(read(a) == "old a");
    CHECK(temporaries_in(s.dir) == 0);
  }
  SUBCASE("one path staged twice is refused") {
    OutputTransaction t;
    t.stage_text(a, "1");
    CHECK_THROWS_AS(t.stage_text(a, "2"), std::logic_error);
  }
}

TEST_CASE("atomic_file: a temporary's name fits wherever its output's does") {
  Scratch s;
  // 244 bytes: a valid name, which the hidden temporary's ~20 bytes used to push past 255.
  const fs::path out = s.dir / (std::string(240, 'n') + ".exr");
  const fs::path t = temporary_path_for(out);
  CHECK(t.filename().string().size() <= 255);
  CHECK(is_glint_temporary(t));
  CHECK(t.parent_path() == s.dir);
  write_text_atomically(out, "long");
  CHECK(read(out) == "long");
  const fs::path longest = s.dir / std::string(255, 'x');
  write_text_atomically(longest, "255");
  CHECK(read(longest) == "255");
  CHECK(temporaries_in(s.dir) == 0);
}

TEST_CASE("atomic_file: a commit that fails part way puts every output back") {
  Scratch s;
  const fs::path a = s.dir / "a.exr", b = s.dir / "b.exr", c = s.dir / "c.png";
  write_text_atomically(a, "old a");
  write_text_atomically(c, "old c");  // b does not exist before
  for (int failing = 1; failing <= 3; ++failing) {
    CAPTURE(failing);
    OutputTransaction t;
    t.stage_text(a, "new a");
    t.stage_text(b, "new b");
    t.stage_text(c, "new c");
    int calls = 0;
    CHECK_THROWS_WITH(t.commit_with([&](const fs::path& from, const fs::path& to) {
      if (++calls == failing) return EPERM;
      return std::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
    }),
                      doctest::Contains("no output of this run was written"));
    CHECK(read(a) == "old a");
    CHECK_FALSE(fs::exists(b));
    CHECK(read(c) == "old c");
    CHECK(temporaries_in(s.dir) == 0);
  }
  OutputTransaction t;
  t.stage_text(a, "new a");
  t.stage_text(b, "new b");
  t.commit();
  CHECK(read(a) == "new a");
  CHECK(read(b) == "new b");
  CHECK(temporaries_in(s.dir) == 0);
}
