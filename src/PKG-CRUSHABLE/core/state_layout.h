// A material model's internal state as named variables packed into one vector of doubles: the
// per-atom state that LAMMPS stores, migrates and writes to restart files. Each model lists its
// state's members once, in packing order (name, meaning, accessor); pack, unpack, the state size,
// each variable's offset and the published layout (name, offset, size) all follow from that list,
// in the spirit of MFront/MGIS behaviours' internal state variables.
#pragma once

#include "tensor.h"

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace crushable {

// One named internal state variable of a model: `size` doubles from `offset` of its packed state.
// Tensors are stored column-major (component [k] of a 3x3 tensor is row k % 3, column k / 3).
struct StateVariable {
  std::string name;
  std::string meaning;
  int offset = 0;
  int size = 1;
};
using StateLayout = std::vector<StateVariable>;

// The variable and component that a name addresses in a layout: "damage", or "crack_damage[2]"
// (1-based) for one component of a variable of several doubles; -1 when it names none, and for a
// variable of several doubles named without its component.
int state_offset(const StateLayout &layout, std::string_view name);

namespace detail {

template <class T> struct Slots;
template <> struct Slots<double> { static constexpr int size = 1; };
template <> struct Slots<bool> { static constexpr int size = 1; };
template <> struct Slots<Mat3> { static constexpr int size = 9; };
template <> struct Slots<Vec3> { static constexpr int size = 3; };
template <std::size_t N> struct Slots<std::array<double, N>> { static constexpr int size = static_cast<int>(N); };

inline void store(double x, double *v) { *v = x; }
inline void store(bool x, double *v) { *v = x ? 1.0 : 0.0; }
inline void store(const Mat3 &x, double *v) { std::copy(x.data(), x.data() + 9, v); }
inline void store(const Vec3 &x, double *v) { std::copy(x.data(), x.data() + 3, v); }
template <std::size_t N> void store(const std::array<double, N> &x, double *v) { std::copy(x.begin(), x.end(), v); }

inline void load(const double *v, double &x) { x = *v; }
inline void load(const double *v, bool &x) { x = *v != 0.0; }
inline void load(const double *v, Mat3 &x) { std::copy(v, v + 9, x.data()); }
inline void load(const double *v, Vec3 &x) { std::copy(v, v + 3, x.data()); }
template <std::size_t N> void load(const double *v, std::array<double, N> &x) { std::copy(v, v + N, x.begin()); }

constexpr bool same(const char *a, std::string_view b) { return std::string_view(a) == b; }

}    // namespace detail

// One member of a model's state: its name, what it is, and how to reach it in the state struct
// (a generic lambda, `[](auto &s) -> auto & { return s.D; }`, so that it serves const and non-const).
template <class Get> struct StateField {
  const char *name;
  const char *meaning;
  Get get;
};
template <class Get> constexpr StateField<Get> state_field(const char *name, const char *meaning, Get get)
{
  return {name, meaning, get};
}

// The packing of a state struct S by its fields, in the order given.
template <class S, class... Get> class StateCodec {
  template <class G> using Member = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<G>()(std::declval<S &>()))>>;
  static constexpr std::array<int, sizeof...(Get)> sizes{detail::Slots<Member<Get>>::size...};

 public:
  static constexpr int kCount = static_cast<int>(sizeof...(Get));

  constexpr explicit StateCodec(StateField<Get>... f) : fields_(f...) {}

  static constexpr int size()
  {
    int n = 0;
    for (const int s : sizes) n += s;
    return n;
  }
  // The offset of field number i in the packed doubles.
  static constexpr int offset_at(int i)
  {
    int n = 0;
    for (int k = 0; k < i; ++k) n += sizes[k];
    return n;
  }
  // The offset of the field of this name (-1 if none): a compile-time constant where the codec is
  // constexpr, for the models' reads of single slots of the packed state.
  constexpr int offset(std::string_view name) const
  {
    return offset_of(name, std::make_index_sequence<sizeof...(Get)>());
  }

  void pack(const S &s, double *v) const
  {
    pack_all(s, v, std::make_index_sequence<sizeof...(Get)>());
  }
  void unpack(const double *v, S &s) const
  {
    unpack_all(v, s, std::make_index_sequence<sizeof...(Get)>());
  }
  S unpack(const double *v) const
  {
    S s;
    unpack(v, s);
    return s;
  }
  StateLayout layout() const
  {
    StateLayout out;
    describe(out, std::make_index_sequence<sizeof...(Get)>());
    return out;
  }

 private:
  template <std::size_t... I> constexpr int offset_of(std::string_view name, std::index_sequence<I...>) const
  {
    int found = -1;
    ((found < 0 && detail::same(std::get<I>(fields_).name, name) ? (found = offset_at(I), 0) : 0), ...);
    return found;
  }
  template <std::size_t... I> void pack_all(const S &s, double *v, std::index_sequence<I...>) const
  {
    (detail::store(std::get<I>(fields_).get(s), v + offset_at(I)), ...);
  }
  template <std::size_t... I> void unpack_all(const double *v, S &s, std::index_sequence<I...>) const
  {
    (detail::load(v + offset_at(I), std::get<I>(fields_).get(s)), ...);
  }
  template <std::size_t... I> void describe(StateLayout &out, std::index_sequence<I...>) const
  {
    (out.push_back({std::get<I>(fields_).name, std::get<I>(fields_).meaning, offset_at(I), sizes[I]}), ...);
  }

  std::tuple<StateField<Get>...> fields_;
};

template <class S, class... Get> constexpr StateCodec<S, Get...> state_codec(StateField<Get>... f)
{
  return StateCodec<S, Get...>(f...);
}

}    // namespace crushable
