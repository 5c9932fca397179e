#include "chatter/sweep/wire.hpp"

#include <memory>
#include <mutex>
#include <set>

#include <flint/flint.h>
#include <mpfr.h>

namespace chatter {
namespace {

// An MPFR value as its precision and the exact hexadecimal text of mpfr_asprintf's %Ra.
void put_mpfr(wire_writer& w, mpfr_srcptr x) {
  char* text = nullptr;
  if (mpfr_asprintf(&text, "%Ra", x) < 0) throw std::runtime_error("wire: mpfr_asprintf failed");
  const std::unique_ptr<char, void (*)(char*)> owned(text, [](char* p) { mpfr_free_str(p); });
  w.raw(static_cast<std::int64_t>(mpfr_get_prec(x)));
  w.text(text);
}

void get_mpfr(wire_reader& r, mpfr_ptr x) {
  std::int64_t bits = 0;
  r.raw(bits);
  const std::string text = r.text();
  mpfr_set_prec(x, static_cast<mpfr_prec_t>(bits));
  if (mpfr_set_str(x, text.c_str(), 0, MPFR_RNDN) != 0) throw std::logic_error("wire: not an MPFR value: " + text);
}

}  // namespace

void put(wire_writer& w, const char* const& message) {
  w.raw(static_cast<std::uint8_t>(message != nullptr));
  if (message != nullptr) w.text(message);
}

void get(wire_reader& r, const char*& message) {
  std::uint8_t given = 0;
  r.raw(given);
  if (given == 0) {
    message = nullptr;
    return;
  }
  static std::mutex guard;
  static std::set<std::string> kept;  // node-based: the texts stay where they are
  const std::lock_guard<std::mutex> lock(guard);
  message = kept.insert(r.text()).first->c_str();
}

void put(wire_writer& w, const mpfr50& x) { put_mpfr(w, x.backend().data()); }
void get(wire_reader& r, mpfr50& x) { get_mpfr(r, x.backend().data()); }
void put(wire_writer& w, const mpfr_dynamic& x) { put_mpfr(w, x.backend().data()); }
void get(wire_reader& r, mpfr_dynamic& x) { get_mpfr(r, x.backend().data()); }

void put(wire_writer& w, const ball& x) {
  char* text = arb_dump_str(x.get());
  const std::unique_ptr<char, void (*)(char*)> owned(text, [](char* p) { flint_free(p); });
  w.text(text);
}

void get(wire_reader& r, ball& x) {
  const std::string text = r.text();
  if (arb_load_str(x.get(), text.c_str()) != 0) throw std::logic_error("wire: not an Arb dump: " + text);
}

}  // namespace chatter
