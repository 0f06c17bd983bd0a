/**
 * \file vtkRAParallel.h
 * \brief Independent pieces of work of very different sizes (organs of a scene, parts of a
 * surface) on every core, in the order the caller gives (the largest first).
 *
 * ra::RunOnEveryCore(order, threads, work) runs work(i) for each i of \a order, each core
 * taking the next entry as it comes free, so that the first entries start first, on different
 * cores. A vtkSMPTools loop over the indices would hand each core a contiguous
 * range, one core the largest few one after another. The cores are the tasks of one
 * vtkSMPTools loop, not threads of our own: VTK's SMP keeps one process-wide "inside a parallel
 * loop" flag, which loops started on threads of our own clear under each other, so that loops
 * nested in theirs run in parallel and their per-thread scratch is overwritten. The first
 * exception a work throws is rethrown once all have ended.
 */
#ifndef vtkRAParallel_h
#define vtkRAParallel_h

#include "vtkSMPTools.h"

#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

namespace ra
{
inline void RunOnEveryCore(const std::vector<std::size_t>& order,
  int threads,
  const std::function<void(std::size_t)>& work)
{
  std::atomic<std::size_t> next{ 0 };
  std::mutex failing;
  std::exception_ptr failure;
  auto drain = [&]()
  {
    for (std::size_t k = next++; k < order.size(); k = next++)
    {
      try
      {
        work(order[k]);
      }
      catch (...)
      {
        const std::lock_guard<std::mutex> lock(failing);
        if (!failure)
        {
          failure = std::current_exception();
        }
      }
    }
  };
  if (threads <= 1 || order.size() <= 1)
  {
    drain(); // one core: each work's own loops keep the cores to themselves
  }
  else
  {
    vtkSMPTools::For(0,
      threads,
      1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType core = begin; core < end; ++core)
        {
          drain();
        }
      });
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}
}

#endif
