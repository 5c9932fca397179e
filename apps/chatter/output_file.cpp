#include "output_file.hpp"

#include <cerrno>
#include <cstring>
#include <random>

#include "chatter/error.hpp"
#include "chatter/plot/figure.hpp"

namespace chatter::cli {

output_file::output_file(std::string path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  if (path_.empty()) throw error("output path is empty");
  if (fs::is_directory(path_)) throw error("'" + path_ + "' is a directory, not a file");
  std::random_device seed;
  // Beside the target, keeping its extension (figure writers go by it): x.png -> x.part123.png.
  const std::string tag = ".part" + std::to_string(seed() % 1000000);
  const auto slash = path_.find_last_of('/');
  const auto dot = path_.find_last_of('.');
  const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  temporary_ = has_extension ? path_.substr(0, dot) + tag + path_.substr(dot) : path_ + tag;
  on_signal_ = std::make_unique<interrupt_cleanup>(temporary_.c_str());
  out_.open(temporary_, std::ios::out | std::ios::trunc);
  if (!out_) throw error("cannot write '" + path_ + "': " + std::strerror(errno));
}

output_file::~output_file() {
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    on_signal_.reset();
  }
}

void output_file::commit() {
  out_.close();
  if (!out_) throw error("writing '" + path_ + "' failed");
  std::filesystem::rename(temporary_, path_);
  committed_ = true;
  on_signal_.reset();
}

std::unique_ptr<output_file> open_output(const std::string& path) {
  return path.empty() ? nullptr : std::make_unique<output_file>(path);
}

std::unique_ptr<output_file> open_figure(const std::string& path) {
  auto ends = [&](const std::string& e) {
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (!path.empty() && !ends(".png") && !ends(".svg")) {
    throw error("--plot '" + path + "': the file must end in .png or .svg");
  }
  return open_output(path);
}

void save_figure(const plot::figure& f, output_file& file) {
  f.save(file.temporary_path());
  file.commit();
}

}  // namespace chatter::cli
