#include "glint/core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>

#include "glint/core/error.h"

namespace glint {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTempTag = ".glint-tmp-";

// `message` with every occurrence of the temporary's name replaced by the output's.
std::string name_the_output(std::string message, const fs::path& temp, const fs::path& path) {
  const std::string from = temp.string(), to = path.string();
  for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at))
    message.replace(at, from.size(), to), at += to.size();
  return message;
}

// Runs write(temp); on an exception removes temp and rethrows naming `path`. InputError
// passes unchanged: it names an input.
void write_temporary(const fs::path& path, const fs::path& temp, const FileWriter& write) {
  try {
    write(temp);
    if (!fs::exists(temp)) throw std::runtime_error(path.string() + ": the writer made no file");
  } catch (const InputError&) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error(name_the_output(e.what(), temp, path));
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
}

void rename_into_place(const fs::path& temp, const fs::path& path) {
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw std::runtime_error(path.string() + ": cannot write: " + ec.message());
  }
}

void create_parent(const fs::path& path) {
  if (!path.has_parent_path()) return;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw std::runtime_error(path.string() + ": cannot create its folder " +
                             path.parent_path().string() + ": " + ec.message());
}

}  // namespace

fs::path temporary_path_for(const fs::path& target) {
  static std::atomic<int> counter{0};  // only makes temp names unique; holds no render state
  return target.parent_path() / ("." + target.filename().string() + kTempTag +
                                 std::to_string(getpid()) + "-" + std::to_string(counter++));
}

bool is_glint_temporary(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.size() > 1 && name[0] == '.' && name.find(kTempTag) != std::string::npos;
}

void write_atomically(const fs::path& path, const FileWriter& write) {
  create_parent(path);
  const fs::path temp = temporary_path_for(path);
  write_temporary(path, temp, write);
  rename_into_place(temp, path);
}

void write_text_atomically(const fs::path& path, const std::string& text) {
  write_atomically(path, [&](const fs::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(temp.string() + ": cannot write");
  });
}

OutputTransaction::~OutputTransaction() {
  if (committed_) return;
  for (const auto& [path, temp] : staged_) {
    std::error_code ignored;
    fs::remove(temp, ignored);
  }
}

void OutputTransaction::stage(const fs::path& path, const FileWriter& write) {
  GLINT_CHECK(!committed_);
  for (const auto& staged : staged_)
    if (staged.first == path)
      throw std::logic_error(path.string() + ": staged twice in one output transaction");
  create_parent(path);
  const fs::path temp = temporary_path_for(path);
  write_temporary(path, temp, write);
  staged_.emplace_back(path, temp);
}

void OutputTransaction::stage_text(const fs::path& path, const std::string& text) {
  stage(path, [&](const fs::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(temp.string() + ": cannot write");
  });
}

void OutputTransaction::commit() {
  GLINT_CHECK(!committed_);
  // Everything is written; refuse before the first rename what a rename would refuse.
  for (const auto& [path, temp] : staged_) {
    std::error_code ec;
    if (fs::is_directory(fs::symlink_status(path, ec)))
      throw std::runtime_error(path.string() +
                               ": is a directory; no output of this run was written");
  }
  for (const auto& [path, temp] : staged_) rename_into_place(temp, path);
  committed_ = true;
}

}  // namespace glint
