#pragma once
/// \file
/// The usual helper for std::visit with one lambda per alternative.

namespace vbi {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace vbi
