#include "core/process.hpp"

namespace carena {

ProcessGroup& process_group() {
  static ProcessGroup group;
  return group;
}

}  // namespace carena
