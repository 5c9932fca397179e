#include <cstdio>

#include <chatter/chatter.hpp>

int main() {
  const chatter::impact_map<chatter::quad> map(
      chatter::parameters<chatter::quad>(chatter::quad(1.1), chatter::quad(0.8)));
  const auto s = map.forward({chatter::quad(0), chatter::quad(1)});
  std::printf("%s\n", chatter::format_real(s.state.tau).c_str());
  return s.what == chatter::event::flight ? 0 : 1;
}
