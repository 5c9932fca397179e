// Writes a one-cell diagram with the installed component hdf5 and reads it back.
#include <cstdio>
#include <string>

#include <chatter/io/diagram_hdf5.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  chatter::hdf5_diagram d;
  d.kappa = {1.8};
  d.initial_conditions = 1;
  d.record = 1;
  d.flight_time = {0.25};
  d.phase = {0.5};
  d.w = {0.75};
  d.event = {0};
  d.attributes = {{"r", "0.8"}};
  chatter::write_hdf5(argv[1], d);
  const auto back = chatter::read_hdf5(argv[1]);
  std::printf("%g %g %g %g\n", back.kappa.at(0), back.flight_time.at(0), back.phase.at(0), back.w.at(0));
  return 0;
}
