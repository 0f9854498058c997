#pragma once
// A visitor from lambdas, one per alternative: std::visit(overloaded{f, g, ...}, variant).
namespace slidebeam {

template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

}  // namespace slidebeam
