#include "glint/core/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "glint/core/error.h"

namespace glint {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTempTag = ".glint-tmp-";

// The temporaries this process has on disk, so that a signal can remove them
// (remove_temporaries_on_signal). Each maps to "" (remove it) or to the target it was moved
// aside from (put it back). Process-wide because a signal is: the one piece of such state in
// core, guarding no result, only what a killed run leaves behind.
struct Temporaries {
  std::mutex mutex;
  std::map<std::string, std::string> paths;
};
Temporaries& temporaries() {
  // Never destroyed: the waiter thread may use it while static destructors run at exit.
  static Temporaries* const t = new Temporaries;
  return *t;
}

void track(const fs::path& temp, const fs::path& restore = {}) {
  std::lock_guard lock(temporaries().mutex);
  temporaries().paths[temp.string()] = restore.string();
}
void untrack(const fs::path& temp) {
  std::lock_guard lock(temporaries().mutex);
  temporaries().paths.erase(temp.string());
}

// `message` with every occurrence of the temporary's name replaced by the output's.
std::string name_the_output(std::string message, const fs::path& temp, const fs::path& path) {
  const std::string from = temp.string(), to = path.string();
  for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at))
    message.replace(at, from.size(), to), at += to.size();
  return message;
}

void remove_quietly(const fs::path& p) {
  std::error_code ignored;
  fs::remove(p, ignored);
  untrack(p);
}

// Runs write(temp); on an exception removes temp and rethrows naming `path`. InputError
// passes unchanged: it names an input.
void write_temporary(const fs::path& path, const fs::path& temp, const FileWriter& write) {
  track(temp);
  try {
    write(temp);
    if (!fs::exists(temp)) throw std::runtime_error(path.string() + ": the writer made no file");
  } catch (const InputError&) {
    remove_quietly(temp);
    throw;
  } catch (const std::exception& e) {
    remove_quietly(temp);
    throw std::runtime_error(name_the_output(e.what(), temp, path));
  } catch (...) {
    remove_quietly(temp);
    throw;
  }
}

int system_rename(const fs::path& from, const fs::path& to) {
  return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

void rename_into_place(const fs::path& temp, const fs::path& path) {
  if (const int e = system_rename(temp, path); e != 0) {
    remove_quietly(temp);
    throw std::runtime_error(path.string() + ": cannot write: " + std::strerror(e));
  }
  untrack(temp);
}

void create_parent(const fs::path& path) {
  if (!path.has_parent_path()) return;
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw std::runtime_error(path.string() + ": cannot create its folder " +
                             path.parent_path().string() + ": " + ec.message());
}

// The longest file name the folder of `target` allows (255 on every Linux file system).
std::size_t name_max(const fs::path& target) {
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const long n = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  return n > 0 ? std::size_t(n) : std::size_t(NAME_MAX);
}

}  // namespace

fs::path temporary_path_for(const fs::path& target) {
  static std::atomic<int> counter{0};  // only makes temp names unique; holds no render state
  const std::string suffix = kTempTag + std::to_string(getpid()) + "-" + std::to_string(counter++);
  std::string name = target.filename().string();
  // "." + name + suffix must fit where the name does: shorten the name's copy in it (the
  // suffix alone keeps it unique within the folder).
  const std::size_t room = name_max(target);
  if (1 + name.size() + suffix.size() > room)
    name.resize(room > 1 + suffix.size() ? room - 1 - suffix.size() : 0);
  return target.parent_path() / ("." + name + suffix);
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
  for (const auto& [path, temp] : staged_) remove_quietly(temp);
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

void OutputTransaction::commit() { commit_with(system_rename); }

void OutputTransaction::commit_with(const Rename& rename) {
  GLINT_CHECK(!committed_);
  // Everything is written; refuse before the first rename what a rename would refuse.
  for (const auto& [path, temp] : staged_) {
    std::error_code ec;
    if (fs::is_directory(fs::symlink_status(path, ec)))
      throw std::runtime_error(path.string() +
                               ": is a directory; no output of this run was written");
  }
  // A signal waits for this lock: it finds the outputs either all kept or all placed.
  std::lock_guard lock(temporaries().mutex);
  auto& tracked = temporaries().paths;
  struct Kept {
    fs::path backup;     // "" when the target did not exist
    bool aside = false;  // the target itself was moved to `backup` (no link possible)
  };
  std::vector<Kept> kept(staged_.size());
  const auto remove_temporaries = [&](std::size_t from) {
    for (std::size_t i = from; i < staged_.size(); ++i) {
      ::unlink(staged_[i].second.c_str());
      tracked.erase(staged_[i].second.string());
    }
  };
  // Puts the kept targets [0, n) back, and `placed` of them over a new output.
  const auto restore = [&](std::size_t n, std::size_t placed) {
    std::string lost;
    for (std::size_t i = 0; i < n; ++i) {
      const fs::path& target = staged_[i].first;
      if (kept[i].backup.empty()) {
        if (i < placed) ::unlink(target.c_str());  // it did not exist before
        continue;
      }
      if (kept[i].aside || i < placed) {
        if (system_rename(kept[i].backup, target) != 0)
          lost += "; the old " + target.string() + " is kept as " + kept[i].backup.string();
      } else {
        ::unlink(kept[i].backup.c_str());  // an extra link; the target was never touched
      }
      tracked.erase(kept[i].backup.string());
    }
    return lost;
  };

  // 1. Keep every existing target; the first one that cannot be kept cannot be replaced.
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    const fs::path& target = staged_[i].first;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(target, ec))) continue;
    kept[i].backup = temporary_path_for(target);
    if (::link(target.c_str(), kept[i].backup.c_str()) == 0) {
      tracked[kept[i].backup.string()] = "";
      continue;
    }
    // No link (another user's file under protected_hardlinks, a file system without hard
    // links): move the target aside, which is what replacing it takes.
    if (const int e = system_rename(target, kept[i].backup); e != 0) {
      kept[i].backup.clear();
      const std::string lost = restore(i, 0);
      remove_temporaries(0);
      throw std::runtime_error(target.string() + ": cannot be replaced (" + std::strerror(e) +
                               "); no output of this run was written" + lost);
    }
    kept[i].aside = true;
    tracked[kept[i].backup.string()] = target.string();
  }
  // 2. Place every output; on a failure put back what was there.
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    const auto& [target, temp] = staged_[i];
    if (const int e = rename(temp, target); e != 0) {
      const std::string lost = restore(staged_.size(), i);
      remove_temporaries(i);
      throw std::runtime_error(target.string() + ": cannot write: " + std::strerror(e) +
                               "; no output of this run was written" + lost);
    }
    tracked.erase(temp.string());
  }
  // 3. Every output is in place: the kept copies go.
  for (const Kept& k : kept)
    if (!k.backup.empty()) {
      ::unlink(k.backup.c_str());
      tracked.erase(k.backup.string());
    }
  committed_ = true;
}

namespace {

void wait_for_signals(sigset_t set) {
  int signo = 0;
  while (sigwait(&set, &signo) != 0) {
  }
  {
    // Holds the lock to the end: no temporary is made or renamed after this point.
    std::lock_guard lock(temporaries().mutex);
    for (const auto& [temp, restore] : temporaries().paths) {
      if (restore.empty())
        ::unlink(temp.c_str());
      else
        ::rename(temp.c_str(), restore.c_str());
    }
    // End by the signal itself, so that the parent (a shell, make, a CI runner) sees why.
    ::signal(signo, SIG_DFL);
    sigset_t one;
    sigemptyset(&one);
    sigaddset(&one, signo);
    pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
    ::raise(signo);
  }
  std::_Exit(128 + signo);  // not reached: the default action of each ends the process
}

}  // namespace

void remove_temporaries_on_signal() {
  sigset_t set;
  sigemptyset(&set);
  int count = 0;
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    // A signal the process was started ignoring (nohup's SIGHUP, SIGINT of a background job
    // in a script) stays ignored: waiting for it would end a run its caller meant to keep.
    struct sigaction current {};
    if (sigaction(s, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    sigaddset(&set, s);
    ++count;
  }
  if (count == 0) return;
  sigset_t old;
  pthread_sigmask(SIG_BLOCK, &set, &old);
  try {
    temporaries();  // constructed before the waiter can use it
    std::thread(wait_for_signals, set).detach();
  } catch (const std::system_error&) {
    pthread_sigmask(SIG_SETMASK, &old, nullptr);  // no waiter: the default actions stay
  }
}

}  // namespace glint
