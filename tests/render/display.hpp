// A display for render tests: the one in $DISPLAY, or a private Xvfb (with Mesa's llvmpipe) the
// test starts itself and stops at the end.
#pragma once

namespace singletrack::test {

// Ensures $DISPLAY names a running X server; returns false (with a message) if none can start.
bool ensure_display();

}  // namespace singletrack::test
