// The checkout's folders (checkout_paths.hpp), from DS_CHECKOUT_DIR, which only this file's
// compile command holds.
#include "checkout_paths.hpp"

namespace drift_seakeeping_test {

const char* checkoutConfigDir() { return DS_CHECKOUT_DIR "/config"; }
const char* checkoutTestDataDir() { return DS_CHECKOUT_DIR "/test/data"; }

}  // namespace drift_seakeeping_test
