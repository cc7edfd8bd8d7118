#include "parallel_tasks.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace coast::post {

void runTasks(int count, int threads, const std::function<void(int)>& task) {
    std::atomic<int> next{0};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto work = [&] {
        for (int t; (t = next.fetch_add(1)) < count;) {
            try {
                task(t);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(errorMutex);
                if (!error) error = std::current_exception();
                next = count;  // the others stop after their current task
            }
        }
    };
    {
        std::vector<std::jthread> helpers;  // joined at the end of the block, also when starting one throws
        for (int h = 1; h < std::min(threads, count); ++h) helpers.emplace_back(work);
        work();
    }
    if (error) std::rethrow_exception(error);
}

int parallelThreads() { return std::max(1, omp_get_max_threads()); }

}  // namespace coast::post
