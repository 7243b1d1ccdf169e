// The checkout's config/ and test/data/ folders for the programs that run from the source tree
// (the tests and the benchmarks). Their sources get this header through `-include
// checkout_paths.hpp` and link ds_checkout_paths (checkout_paths.cpp), the one translation unit
// compiled with the checkout's absolute path: the other compile commands do not depend on where
// the checkout is, so ccache shares their objects between clones (DEVELOPERS.md).
#pragma once

namespace drift_seakeeping_test {
const char* checkoutConfigDir();    ///< <checkout>/config
const char* checkoutTestDataDir();  ///< <checkout>/test/data
}  // namespace drift_seakeeping_test

#ifndef DS_CONFIG_DIR
#define DS_CONFIG_DIR (::drift_seakeeping_test::checkoutConfigDir())
#endif
#ifndef DS_TEST_DATA_DIR
#define DS_TEST_DATA_DIR (::drift_seakeeping_test::checkoutTestDataDir())
#endif
