#pragma once
// Replaces the global operator new/delete of the test executable that includes this header
// (include it in exactly one file of an executable): gAllocations counts the calling thread's
// heap allocations, so that hot-path functions can be shown not to allocate while other
// threads (a planner worker, a record writer) go about their business.
#include <cstdlib>
#include <new>

// Counts heap allocations so that the hot-path functions can be shown not to allocate.
// (GCC cannot see that the replaced new and delete pair malloc with free.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
thread_local std::size_t gAllocations = 0;
}
void* operator new(std::size_t size) {
    ++gAllocations;
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
    return operator new(size);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
