#include "objsearch/error.hpp"
// Error is header-only; this unit keeps a home for its vtable.
