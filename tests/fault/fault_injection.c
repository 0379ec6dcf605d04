// A preloaded library (LD_PRELOAD) that makes chosen writes fail, as a full disk or a failing
// device would: tests/test_fault_injection.cpp runs geosph under it and expects a clean stop and
// a bit-for-bit restart. Set by the environment:
//   GEOSPH_FAULT_PATH   a part of the path of the files to fail (without it nothing fails)
//   GEOSPH_FAULT_OP     write (write, pwrite, writev: the default) or rename
//   GEOSPH_FAULT_CALL   the matching call that fails first, from 1 (default 1); the later ones
//                       fail too, as a full disk stays full
//   GEOSPH_FAULT_ERRNO  ENOSPC (default), EIO or EDQUOT
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static long matching_calls = 0;

static int fault_errno(void) {
  const char* e = getenv("GEOSPH_FAULT_ERRNO");
  if (e && strcmp(e, "EIO") == 0) return EIO;
  if (e && strcmp(e, "EDQUOT") == 0) return EDQUOT;
  return ENOSPC;
}

static int op_is(const char* op) {
  const char* o = getenv("GEOSPH_FAULT_OP");
  return strcmp(o && *o ? o : "write", op) == 0;
}

// Whether this call on `path` is one that fails (counting the matching calls).
static int fails(const char* path) {
  const char* want = getenv("GEOSPH_FAULT_PATH");
  if (!want || !*want || !path || !strstr(path, want)) return 0;
  const char* first = getenv("GEOSPH_FAULT_CALL");
  const long from = first ? atol(first) : 1;
  return ++matching_calls >= from;
}

static int fd_fails(int fd) {
  if (fd <= 2 || !op_is("write")) return 0;
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return 0;
  path[n] = '\0';
  return fails(path);
}

#define NEXT(name) ((__typeof__(&name))dlsym(RTLD_NEXT, #name))

ssize_t write(int fd, const void* buf, size_t count) {
  if (fd_fails(fd)) {
    errno = fault_errno();
    return -1;
  }
  return NEXT(write)(fd, buf, count);
}

ssize_t writev(int fd, const struct iovec* iov, int iovcnt) {
  if (fd_fails(fd)) {
    errno = fault_errno();
    return -1;
  }
  return NEXT(writev)(fd, iov, iovcnt);
}

ssize_t pwrite(int fd, const void* buf, size_t count, off_t offset) {
  if (fd_fails(fd)) {
    errno = fault_errno();
    return -1;
  }
  return NEXT(pwrite)(fd, buf, count, offset);
}

ssize_t pwrite64(int fd, const void* buf, size_t count, off_t offset) {
  if (fd_fails(fd)) {
    errno = fault_errno();
    return -1;
  }
  return NEXT(pwrite64)(fd, buf, count, offset);
}

int rename(const char* from, const char* to) {
  if (op_is("rename") && fails(to)) {
    errno = fault_errno();
    return -1;
  }
  return NEXT(rename)(from, to);
}
