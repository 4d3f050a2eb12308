// A path of data members, such as &RobotParams::pwm then &PwmParams::battery_v,
// as one accessor. It lets a declaration put a key where the YAML has it
// (battery_v at the top of robot.yaml) while the value lives where the core
// wants it (inside PwmParams), without a mirror struct in between.
#pragma once

namespace ddsbot::config {

template <class M>
struct MemberTraits;
template <class C, class T>
struct MemberTraits<T C::*> {
  using Owner = C;
  using Type = T;
};

template <auto... Members>
struct MemberPath;

template <auto M>
struct MemberPath<M> {
  using Owner = typename MemberTraits<decltype(M)>::Owner;
  using Type = typename MemberTraits<decltype(M)>::Type;
  static Type& get(Owner& owner) { return owner.*M; }
  static const Type& get(const Owner& owner) { return owner.*M; }
};

template <auto M, auto N, auto... Rest>
struct MemberPath<M, N, Rest...> {
  using Owner = typename MemberTraits<decltype(M)>::Owner;
  using Inner = MemberPath<N, Rest...>;
  using Type = typename Inner::Type;
  static Type& get(Owner& owner) { return Inner::get(owner.*M); }
  static const Type& get(const Owner& owner) { return Inner::get(owner.*M); }
};

}  // namespace ddsbot::config
