#pragma once
// Output files that appear only when the whole run is complete. Each is written to a temporary
// beside its target; commit() closes and checks it, and main renames every committed file into
// place together (publish_outputs) once the run has succeeded and standard output is written, or
// removes them all if it failed (discard_outputs). Files are checked before any computation, so an
// unwritable path is an error before work is done; their temporaries exist only while the results
// are written. A target that exists and is not a regular
// file (a FIFO, a device) is written to directly; a symbolic link is followed, so the link stays
// and the file it names is replaced.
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

  std::ostream& stream();
  // For writers that open the file themselves (figures): write here, then commit().
  const std::string& temporary_path() const { return temporary_; }
  // Complete: closed and checked; put in place with the run's other outputs by publish_outputs().
  void commit();
  // Another rank of a team writes nowhere: rank 0 writes the file (its stream() is /dev/null, and
  // writers that open the file themselves skip it).
  bool discarded() const { return discarded_; }

 private:
  void open_target();  // rank 0's (or the lone process's) checks and temporary

  std::string path_;                              // as given, for messages
  std::string target_;                            // the file replaced: path_ with symbolic links followed
  std::string temporary_;                         // target_ itself when writing directly
  bool direct_ = false;                           // a FIFO or device: no temporary, no rename
  std::unique_ptr<interrupt_cleanup> on_signal_;  // removes the temporary if a signal stops the run
  std::ofstream out_;
  bool committed_ = false;
  bool discarded_ = false;
};

// The output file for an option, or none if the option was not given.
std::unique_ptr<output_file> open_output(const std::string& path);

// The same for --plot (its name was checked by the option).
std::unique_ptr<output_file> open_figure(const std::string& path);

// Draws f into the figure file and commits it.
void save_figure(const plot::figure& f, output_file& file);

// Renames every committed file into place (main, after a successful run).
void publish_outputs();
// Removes every committed file's temporary (main, after a failed run).
void discard_outputs();

}  // namespace chatter::cli
