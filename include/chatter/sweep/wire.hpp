#pragma once
// Results of sweep items as bytes, to send them between the processes of a team
// (process_team.hpp) and read them back exactly: the same bits, the same precision.
// Floating types and other trivially copyable values travel as their bytes, MPFR numbers and
// balls as exact text (hexadecimal significands, Arb's own dump), strings with their length.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "chatter/ball.hpp"
#include "chatter/error.hpp"
#include "chatter/real_types.hpp"

namespace chatter {

class wire_writer {
 public:
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void raw(const T& x) { bytes_.append(reinterpret_cast<const char*>(&x), sizeof x); }
  void text(std::string_view s) {
    raw(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class wire_reader {
 public:
  explicit wire_reader(std::string_view bytes) : rest_(bytes) {}
  template <class T>
  requires std::is_trivially_copyable_v<T>
  void raw(T& x) { take(sizeof x, &x); }
  std::string text() {
    std::uint64_t n = 0;
    raw(n);
    std::string s(n, '\0');
    take(n, s.data());
    return s;
  }
  bool done() const { return rest_.empty(); }

 private:
  void take(std::size_t n, void* to) {
    if (rest_.size() < n) throw std::logic_error("wire: a message ends inside a value");
    std::memcpy(to, rest_.data(), n);
    rest_.remove_prefix(n);
  }
  std::string_view rest_;
};

// A struct travels member by member: wire_members(const T*), found by argument-dependent lookup
// beside the struct, returns a tuple of its members' pointers, and put and get follow from that
// one list.
template <class T>
concept wire_struct = requires(const T* p) {
  wire_members(p);
};

template <wire_struct T>
void put(wire_writer& w, const T& x);
template <wire_struct T>
void get(wire_reader& r, T& x);

// Other values without pointers: their bytes.
template <class T>
requires(std::is_trivially_copyable_v<T> && !std::is_pointer_v<T> && !wire_struct<T>) void put(wire_writer& w,
                                                                                               const T& x) {
  w.raw(x);
}
template <class T>
requires(std::is_trivially_copyable_v<T> && !std::is_pointer_v<T> && !wire_struct<T>) void get(wire_reader& r, T& x) {
  r.raw(x);
}

inline void put(wire_writer& w, const std::string& s) { w.text(s); }
inline void get(wire_reader& r, std::string& s) { s = r.text(); }

// A static message (a literal, nullptr allowed): on the receiving side the same text, kept for
// the life of the process (messages come from a small fixed set).
void put(wire_writer& w, const char* const& message);
void get(wire_reader& r, const char*& message);

inline void put(wire_writer& w, const quad& x) { w.raw(x.backend().value()); }
inline void get(wire_reader& r, quad& x) {
  __float128 v = 0;
  r.raw(v);
  x = quad(v);
}
void put(wire_writer& w, const mpfr50& x);
void get(wire_reader& r, mpfr50& x);
void put(wire_writer& w, const mpfr_dynamic& x);  // with its precision
void get(wire_reader& r, mpfr_dynamic& x);
void put(wire_writer& w, const ball& x);  // exact, and its precision
void get(wire_reader& r, ball& x);

template <class T>
void put(wire_writer& w, const std::vector<T>& v) {
  w.raw(static_cast<std::uint64_t>(v.size()));
  for (const T& x : v) put(w, x);
}
template <class T>
void get(wire_reader& r, std::vector<T>& v) {
  std::uint64_t n = 0;
  r.raw(n);
  v.resize(n);
  for (T& x : v) get(r, x);
}

template <wire_struct T>
void put(wire_writer& w, const T& x) {
  std::apply([&](auto... member) { (put(w, x.*member), ...); }, wire_members(&x));
}
template <wire_struct T>
void get(wire_reader& r, T& x) {
  std::apply([&](auto... member) { (get(r, x.*member), ...); }, wire_members(static_cast<const T*>(&x)));
}

}  // namespace chatter
