#pragma once
// An output file that appears only when complete: the text goes to a temporary
// file beside it, which replaces the target on commit(). Opened before any
// computation, so an unwritable path is an error before work is done.
#include <filesystem>
#include <fstream>
#include <string>

namespace chatter::cli {

class output_file {
 public:
  explicit output_file(std::string path);
  ~output_file();  // removes the temporary file unless committed
  output_file(const output_file&) = delete;
  output_file& operator=(const output_file&) = delete;

  std::ostream& stream() { return out_; }
  // For writers that open the file themselves (figures): write here, then commit().
  const std::string& temporary_path() const { return temporary_; }
  void commit();

 private:
  std::string path_;
  std::string temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace chatter::cli
