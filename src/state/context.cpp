#include "state/context.h"

namespace utahgl {

namespace {
thread_local Context* t_current = nullptr;
}

Context* current_context() { return t_current; }
void set_current_context(Context* ctx) { t_current = ctx; }

}  // namespace utahgl
