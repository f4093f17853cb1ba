// glint/core/function_ref.h -- a non-owning reference to a callable, for the parallel loops.
//
// A std::function built from a lambda that captures more than two pointers' worth allocates
// its copy on the heap; the loops of a frame pass such lambdas many times a frame. FunctionRef
// stores only a pointer to the caller's callable and one to a function that calls it, so
// passing one allocates nothing. The callable must outlive the FunctionRef: pass it down a
// call, never store it beyond one.
#pragma once

#include <type_traits>
#include <utility>

namespace glint {

template <typename Signature>
class FunctionRef;

template <typename R, typename... Args>
class FunctionRef<R(Args...)> {
 public:
  FunctionRef() = default;  // empty: explicit operator bool() is false, calling it is an error

  // From any callable (not another FunctionRef), by reference.
  template <typename F,
            typename = std::enable_if_t<!std::is_same_v<std::remove_cvref_t<F>, FunctionRef> &&
                                        std::is_invocable_r_v<R, F&, Args...>>>
  FunctionRef(F&& f)  // NOLINT: implicit, like std::function's
      : callable_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
        call_([](void* c, Args... args) -> R {
          return (*static_cast<std::remove_reference_t<F>*>(c))(std::forward<Args>(args)...);
        }) {}

  R operator()(Args... args) const { return call_(callable_, std::forward<Args>(args)...); }
  explicit operator bool() const { return call_ != nullptr; }

 private:
  void* callable_ = nullptr;
  R (*call_)(void*, Args...) = nullptr;
};

}  // namespace glint
