// The generated shark's eight fins: the one list that the anatomy (where each fin is), the mesh
// (which surface a vertex is on) and the skin weights (which bones move it) share.
#pragma once

#include <cstdint>

namespace sharksim {

enum class Fin : std::uint8_t {
  PectoralLeft,
  PectoralRight,
  PelvicLeft,
  PelvicRight,
  FirstDorsal,
  SecondDorsal,
  Anal,
  Caudal
};

// Which surface of the mesh a vertex belongs to: the body or one fin. One byte per vertex.
class MeshPart {
 public:
  constexpr MeshPart() = default;  // the body
  static constexpr MeshPart body() { return MeshPart(); }
  static constexpr MeshPart of(Fin fin) { return MeshPart(1 + static_cast<std::uint8_t>(fin)); }

  constexpr bool isBody() const { return code_ == 0; }
  // Only for a fin part (!isBody()).
  constexpr Fin fin() const { return static_cast<Fin>(code_ - 1); }

  friend constexpr bool operator==(MeshPart a, MeshPart b) { return a.code_ == b.code_; }
  friend constexpr bool operator!=(MeshPart a, MeshPart b) { return a.code_ != b.code_; }
  friend constexpr bool operator<(MeshPart a, MeshPart b) { return a.code_ < b.code_; }

 private:
  constexpr explicit MeshPart(int code) : code_(static_cast<std::uint8_t>(code)) {}
  std::uint8_t code_ = 0;
};

}  // namespace sharksim
