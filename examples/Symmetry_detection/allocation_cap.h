// The global allocation functions of a program that reads its input with
// read_input.h: as the standard ones (malloc and free, the new-handler),
// except that while a file is read no single allocation may exceed
// `detect_symmetries_program::reading_allocation_cap` (std::bad_alloc).
// Include it in one translation unit of the program. All the replaceable
// forms but the aligned ones are replaced, so that every block is freed by
// the family that allocated it (AddressSanitizer checks that).
#ifndef SYMMETRY_DETECTION_EXAMPLE_ALLOCATION_CAP_H
#define SYMMETRY_DETECTION_EXAMPLE_ALLOCATION_CAP_H

#include "read_input.h"

#include <cstdlib>
#include <new>

namespace detect_symmetries_program {

inline void* allocate(std::size_t size)
{
  const std::size_t cap = reading_allocation_cap.load(std::memory_order_relaxed);
  if(cap != 0 && size > cap)
    throw std::bad_alloc();
  for(;;) {
    if(void* p = std::malloc(size ? size : 1))
      return p;
    const std::new_handler handler = std::get_new_handler();
    if(!handler)
      throw std::bad_alloc();
    handler();
  }
}

inline void* allocate(std::size_t size, const std::nothrow_t&) noexcept
{
  try {
    return allocate(size);
  } catch(...) {
    return nullptr;
  }
}

} // namespace detect_symmetries_program

void* operator new(std::size_t size) { return detect_symmetries_program::allocate(size); }
void* operator new[](std::size_t size) { return detect_symmetries_program::allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t& tag) noexcept
{
  return detect_symmetries_program::allocate(size, tag);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept
{
  return detect_symmetries_program::allocate(size, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

#endif // SYMMETRY_DETECTION_EXAMPLE_ALLOCATION_CAP_H
