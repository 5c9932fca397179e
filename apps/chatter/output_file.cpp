#include "output_file.hpp"

#include <cerrno>
#include <cstring>
#include <random>

#include "chatter/error.hpp"

namespace chatter::cli {

output_file::output_file(std::string path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  if (path_.empty()) throw error("output path is empty");
  if (fs::is_directory(path_)) throw error("'" + path_ + "' is a directory, not a file");
  std::random_device seed;
  temporary_ = path_ + ".part" + std::to_string(seed() % 1000000);
  out_.open(temporary_, std::ios::out | std::ios::trunc);
  if (!out_) throw error("cannot write '" + path_ + "': " + std::strerror(errno));
}

output_file::~output_file() {
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void output_file::commit() {
  out_.close();
  if (!out_) throw error("writing '" + path_ + "' failed");
  std::filesystem::rename(temporary_, path_);
  committed_ = true;
}

}  // namespace chatter::cli
