#include "state_layout.h"

#include <cstdlib>

namespace crushable {

int state_offset(const StateLayout &layout, std::string_view name)
{
  int component = 0;    // none given
  std::string_view base = name;
  const std::size_t open = name.find('[');
  if (open != std::string_view::npos) {
    if (name.back() != ']' || open + 2 > name.size() - 1) return -1;
    const std::string digits(name.substr(open + 1, name.size() - open - 2));
    char *end = nullptr;
    const long k = std::strtol(digits.c_str(), &end, 10);
    if (end == digits.c_str() || *end != '\0' || k < 1) return -1;
    component = static_cast<int>(k);
    base = name.substr(0, open);
  }
  for (const StateVariable &v : layout) {
    if (v.name != base) continue;
    if (component == 0) return v.size == 1 ? v.offset : -1;
    if (component > v.size) return -1;
    return v.offset + component - 1;
  }
  return -1;
}

}    // namespace crushable
