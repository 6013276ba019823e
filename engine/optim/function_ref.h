// A non-owning reference to a callable, for the callbacks of the drivers in optim/ that are called
// within one call of the driver (frequency exchange, bisection, line search). Unlike std::function
// it never allocates and never copies the callable: a lambda with any captures costs one indirect
// call. It must not outlive the callable it refers to, so it is a parameter type only (passing a
// lambda directly is safe: the temporary lives until the driver returns).
#pragma once

#include <type_traits>
#include <utility>

namespace ew::optim {

template <class Signature>
class FunctionRef;

template <class R, class... Args>
class FunctionRef<R(Args...)> {
 public:
  template <class F>
    requires(!std::is_same_v<std::remove_cvref_t<F>, FunctionRef> &&
             std::is_invocable_r_v<R, F&, Args...>)
  FunctionRef(F&& f) noexcept  // NOLINT(google-explicit-constructor): used like std::function
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
        call_([](void* o, Args... args) -> R {
          return (*static_cast<std::remove_reference_t<F>*>(o))(std::forward<Args>(args)...);
        }) {}

  R operator()(Args... args) const { return call_(object_, std::forward<Args>(args)...); }

 private:
  void* object_;
  R (*call_)(void*, Args...);
};

}  // namespace ew::optim
