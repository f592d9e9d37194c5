#pragma once
// The numbers every counter returns: solution trees and sequences (DESIGN §7), exact. A header
// of its own so that the counting passes need not include TreeCounter to name them.

#include <gmpxx.h>

namespace aoplan {

using Count = mpz_class;

struct TreeCounts {
    Count trees;
    Count sequences;
};

}  // namespace aoplan
