#pragma once
// Temporaries that a signal must not leave behind. SIGINT, SIGTERM and SIGHUP remove every
// registered temporary file and then end the process by the same signal (the shell sees
// 128 + its number: 130, 143, 129), so an interrupted run leaves neither a partial target nor a
// NAME.partNNNN file. The handler only calls unlink on paths registered in advance, which is
// safe in a signal handler; registration happens on the main thread.

namespace chatter::cli {

// Installs the handlers (once, from main).
void install_interrupt_cleanup();

// A temporary file removed if a signal stops the run while this object lives. The path must
// outlive the registration (output_file keeps both).
class interrupt_cleanup {
 public:
  explicit interrupt_cleanup(const char* path);
  ~interrupt_cleanup();
  interrupt_cleanup(const interrupt_cleanup&) = delete;
  interrupt_cleanup& operator=(const interrupt_cleanup&) = delete;

 private:
  int slot_ = -1;  // -1: no free slot (the file is then not removed on a signal)
};

}  // namespace chatter::cli
