#pragma once
// The concrete precisions the library is instantiated for, and their names as
// the command line spells them.
#include <boost/multiprecision/float128.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include <string_view>

namespace chatter {

// IEEE binary128 through libquadmath: 113-bit significand.
using quad = boost::multiprecision::float128;

// 50 decimal digits (about 166 bits). Expression templates are off so that
// `auto` in generic code always holds a value, never an unevaluated expression.
using mpfr50 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<50>,
                                             boost::multiprecision::et_off>;

template <class Real>
constexpr std::string_view precision_name();
template <>
constexpr std::string_view precision_name<double>() { return "double"; }
template <>
constexpr std::string_view precision_name<long double>() { return "long-double"; }
template <>
constexpr std::string_view precision_name<quad>() { return "quad"; }
template <>
constexpr std::string_view precision_name<mpfr50>() { return "mpfr50"; }

}  // namespace chatter
