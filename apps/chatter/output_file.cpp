#include "output_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <random>
#include <vector>

#include "chatter/error.hpp"
#include "chatter/plot/figure.hpp"
#include "run_team.hpp"

namespace chatter::cli {

namespace {

namespace fs = std::filesystem;

// Committed files waiting for the end of the run; each keeps its signal guard until renamed.
struct pending_output {
  std::string temporary, target;
  std::unique_ptr<interrupt_cleanup> on_signal;
  std::unique_ptr<std::string> guarded_path;  // the string the guard points to
};

std::vector<pending_output>& pending() {
  static std::vector<pending_output> files;
  return files;
}

// The file a path names, symbolic links followed, also to a target that does not exist yet.
std::string resolved(const std::string& path) {
  fs::path p = path;
  for (int hops = 0; hops < 40; ++hops) {  // the kernel's own limit on a chain of links
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) return p.string();
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  throw error("'" + path + "': too many levels of symbolic links");
}

// The files this run's outputs replace (absolute, normalised): each may be named once, or one
// output would overwrite another.
void claim(const std::string& target, const std::string& path) {
  static std::vector<std::string> claimed;
  std::error_code ec;
  std::string key = fs::weakly_canonical(fs::absolute(target, ec), ec).string();
  if (ec) key = target;
  if (std::find(claimed.begin(), claimed.end(), key) != claimed.end()) {
    throw error("'" + path + "': named for two outputs of this run; each needs a file of its own");
  }
  claimed.push_back(key);
}

}  // namespace

output_file::output_file(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw error("output path is empty");
  std::string failure;
  if (writes_output()) {
    try {
      open_target();
    } catch (const error& e) {
      failure = e.what();
    }
  } else {  // another rank of a team: rank 0 writes the file
    discarded_ = true;
    direct_ = true;
    target_ = temporary_ = "/dev/null";
    out_.open(temporary_);
  }
  // Before any sweep, so that the other ranks do not wait in one for a rank 0 that has failed.
  failure = rank0_failure(failure);
  if (!failure.empty()) throw error(failure);
}

void output_file::open_target() {
  std::error_code ec;
  const fs::file_status status = fs::status(path_, ec);
  if (fs::is_directory(status)) throw error("'" + path_ + "' is a directory, not a file");
  direct_ = fs::exists(status) && !fs::is_regular_file(status);
  target_ = direct_ ? path_ : resolved(path_);
  if (!direct_) claim(target_, path_);
  if (direct_) {
    temporary_ = target_;
  } else {
    std::random_device seed;
    // Beside the target, keeping its extension (figure writers go by it): x.png -> x.part123.png.
    const std::string tag = ".part" + std::to_string(seed() % 1000000);
    const auto slash = target_.find_last_of('/');
    const auto dot = target_.find_last_of('.');
    const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
    temporary_ = has_extension ? target_.substr(0, dot) + tag + target_.substr(dot) : target_ + tag;
    on_signal_ = std::make_unique<interrupt_cleanup>(temporary_.c_str());
  }
  out_.open(temporary_, std::ios::out | std::ios::trunc);
  if (!out_) throw error("cannot write '" + path_ + "': " + std::strerror(errno));
  if (!direct_) {
    // Writable: checked. The temporary appears again when the results are written (stream(), or
    // a figure or HDF5 writer at temporary_path()), so that a run killed while it computes,
    // even by SIGKILL, leaves nothing beside the target.
    out_.close();
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

std::ostream& output_file::stream() {
  if (!out_.is_open() && !committed_) {
    out_.clear();
    out_.open(temporary_, std::ios::out | std::ios::trunc);
    if (!out_) throw error("cannot write '" + path_ + "': " + std::strerror(errno));
  }
  return out_;
}

output_file::~output_file() {
  if (!committed_) {
    out_.close();
    if (!direct_) {
      std::error_code ignored;
      fs::remove(temporary_, ignored);
    }
    on_signal_.reset();
  }
}

void output_file::commit() {
  if (out_.is_open()) {
    out_.close();
    if (!out_) throw error("writing '" + path_ + "' failed");
  } else if (!direct_) {
    std::error_code ec;
    if (!fs::exists(temporary_, ec)) {  // nothing was written: an empty file
      stream();
      out_.close();
    }
  }
  committed_ = true;
  if (direct_) return;
  // The guard points into temporary_; hand both to the pending list, which outlives this object.
  auto kept = std::make_unique<std::string>(temporary_);
  on_signal_ = std::make_unique<interrupt_cleanup>(kept->c_str());
  pending().push_back({temporary_, target_, std::move(on_signal_), std::move(kept)});
}

std::unique_ptr<output_file> open_output(const std::string& path) {
  return path.empty() ? nullptr : std::make_unique<output_file>(path);
}

std::unique_ptr<output_file> open_figure(const std::string& path) { return open_output(path); }

void save_figure(const plot::figure& f, output_file& file) {
  if (!file.discarded()) f.save(file.temporary_path());
  file.commit();
}

void publish_outputs() {
  for (pending_output& p : pending()) {
    std::error_code ec;
    fs::rename(p.temporary, p.target, ec);
    if (ec) throw error("cannot put '" + p.target + "' in place: " + ec.message());
    p.on_signal.reset();
  }
  pending().clear();
}

void discard_outputs() {
  for (pending_output& p : pending()) {
    std::error_code ignored;
    fs::remove(p.temporary, ignored);
    p.on_signal.reset();
  }
  pending().clear();
}

}  // namespace chatter::cli
