#pragma once
#include <functional>

namespace coast::post {

// Runs task(0) … task(count − 1), each once, on the calling thread and up to threads − 1 threads started
// for the call, which take the next task as they finish one; returns when all are done and rethrows the
// first exception of a task. Unlike an OpenMP loop it leaves no threads spinning afterwards: between two
// parts they would take the core of the thread reading the next part.
void runTasks(int count, int threads, const std::function<void(int)>& task);

// The threads a parallel step uses: OpenMP's count (OMP_NUM_THREADS, else the cores).
int parallelThreads();

}  // namespace coast::post
