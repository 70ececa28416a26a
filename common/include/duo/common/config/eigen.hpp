#pragma once
// Fixed-size Eigen vectors as config values, written as lists: `k: [2.0, 3.0]`. Included by
// the components that use Eigen (the common library itself does not depend on it).

#include <Eigen/Core>

#include "duo/common/config/codec.hpp"

namespace duo::config {

template <int N>
struct Codec<Eigen::Matrix<double, N, 1>> {
  using Vector = Eigen::Matrix<double, N, 1>;
  static Vector decode(const Field& f) {
    const auto v = f.numbers(N, ("a list of " + std::to_string(N) + " numbers").c_str());
    Vector out;
    for (int i = 0; i < N; ++i) out[i] = v[static_cast<std::size_t>(i)];
    return out;
  }
  static std::string encode(const Vector& v) { return detail::encode_numbers(v.data(), N); }
  static std::string check(const Vector& v, const Rule& r, const std::string& unit) {
    return detail::check_numbers(v.data(), N, r, unit);
  }
};

}  // namespace duo::config
