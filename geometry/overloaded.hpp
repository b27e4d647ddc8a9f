// A visitor built from lambdas, one per alternative of a std::variant (path elements).
#pragma once

namespace girdle {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace girdle
