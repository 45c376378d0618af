#include "input/key_presses.hpp"

#include <algorithm>

namespace singletrack::render {

void KeyPresses::on_key(int key, int action) {
  if (action == kPress) queued_.push_back(key);
}

bool KeyPresses::pressed(int key) const {
  return std::find(queued_.begin(), queued_.end(), key) != queued_.end();
}

}  // namespace singletrack::render
