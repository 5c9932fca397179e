#pragma once
// An output file that appears only when complete: the text goes to a temporary
// file beside it, which replaces the target on commit(). Opened before any
// computation, so an unwritable path is an error before work is done.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "interrupt_cleanup.hpp"

namespace chatter::plot {
class figure;
}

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
  std::unique_ptr<interrupt_cleanup> on_signal_;  // removes the temporary if a signal stops the run
  std::ofstream out_;
  bool committed_ = false;
};

// The output file for an option, or none if the option was not given.
std::unique_ptr<output_file> open_output(const std::string& path);

// The same for --plot, whose path must end in .png or .svg (checked before anything is opened).
std::unique_ptr<output_file> open_figure(const std::string& path);

// Draws f into the figure file and puts it in place.
void save_figure(const plot::figure& f, output_file& file);

}  // namespace chatter::cli
