#pragma once
// The simulation that owns a session directory, as its visualizer sees it: its pid (from
// owner.pid), whether it has certainly ended, and the visualizer's life tied to it, so that a
// visualizer never waits out its timeouts for a simulation that is no more.

#include <sys/types.h>

#include <string>

namespace ergon::ipc {

/// The pid that the session directory open as `directoryFd` names as its owner (owner.pid,
/// the simulation's), 0 when there is none or it cannot be read.
pid_t sessionOwnerPid(int directoryFd);

/// True when the simulation that made the session directory open as `directoryFd` has
/// certainly ended: the directory has been removed, or nobody holds its lock (docs/protocol.md
/// 2.4) and its owner pid is no running process (gone, or a zombie). False while it may still
/// run or when it cannot be told (no owner file, the pid taken by another process).
bool sessionOwnerGone(int directoryFd);

/// sessionOwnerGone for the session directory at `directory` (false when it cannot be opened).
bool sessionOwnerGone(const std::string& directory);

/// What endWithSessionOwner found.
enum class OwnerTie {
  Tied,       ///< the parent is the owner; this process gets the signal when it ends
  NotParent,  ///< the owner is no ancestor of this process, or it is unknown
  OwnerGone,  ///< the owner has already ended
  Watched,    ///< the owner is a further ancestor (e.g. xvfb-run between): a thread watches it
};

/// For a visualizer that the simulation started itself: when this process's parent is the
/// owner of `directory`, asks the kernel to send `signal` to this process as soon as the
/// parent ends (Linux PR_SET_PDEATHSIG; elsewhere NotParent), so that the visualizer never
/// outlives its simulation. The kernel sends it when the parent's thread that started this
/// process ends, so a simulation must start its visualizer on a thread that outlives it (the
/// peer thread, which waits for the visualizer before it ends). When the owner is not the
/// parent but a further ancestor (the simulation started `xvfb-run ergon-visual ...`), a
/// detached thread waits on a pidfd of the owner (Linux pidfd_open) and sends `signal` to
/// this process when it ends, however it ends (Watched). OwnerGone when the owner has
/// already ended, before or while the tie was made.
OwnerTie endWithSessionOwner(const std::string& directory, int signal);

}  // namespace ergon::ipc
