// A DDS domain for this test process only, so that tests running in parallel (ctest -j) never
// talk to each other: the first of domains 1-100 whose lock file this process can lock, held
// until it exits. Domains above 101 are avoided: their UDP ports fall into Linux's ephemeral
// range (32768-60999), where any process's outgoing socket can already hold one.
// Computed once, in the test process, before any fork.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>

inline int TestDomain() {
  static const int domain = [] {
    for (int d = 1; d <= 100; ++d) {
      const std::string path = "/tmp/evogait-test-dds-domain-" + std::to_string(d) + ".lock";
      const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // the descriptor stays open: the lock
      close(fd);                                         // lasts as long as the process
    }
    return 1 + static_cast<int>(getpid() % 100);  // every lock taken: fall back to the pid
  }();
  return domain;
}
