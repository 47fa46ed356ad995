"""The fork server inside its long-lived sandbox: it forks one confined child per launch.

This file runs as ``python -I -S zygote.py CONFIG`` inside one bubblewrap sandbox built like the
per-submission one (see :mod:`autograder.sandbox.forkserver`), with only the capabilities it
needs to confine its children. It runs in one of two modes (``CONFIG["userns"]``):

root
    The grader is root: the server runs as root in a privileged sandbox with ``CAP_SETUID``,
    ``CAP_SETGID`` (to give each child the run's own uid), ``CAP_SYS_ADMIN`` (for the child's
    mounts) and ``CAP_SETPCAP`` (to empty its bounding set).
userns
    The grader is an ordinary user: the server runs as that user in bubblewrap's user namespace,
    with ``CAP_SYS_ADMIN`` there only. There is one uid, so runs are kept apart by namespaces
    alone: each child also gets its own PID namespace (it is its PID 1: it can neither see nor
    signal the server or another run, and when it ends, everything it started ends with it) and
    its own user namespace (so that ``RLIMIT_NPROC`` counts its own processes only, on Linux
    5.14 and later, and with further user namespaces forbidden in it). A small keeper process,
    outside the run's PID namespace, waits for it and kills it when told.

It is trusted runner code: it never runs student code and never reads a job's contents; it
imports what submissions commonly import, then waits for orders on its control socket (file
descriptor 3, ``SOCK_SEQPACKET``, one JSON object per packet):

``{"op": "spawn", "id": N, "job": NAME, "uid": U, "limits": {...}}`` with one file descriptor
    (``U`` is ``null`` in the userns mode)
    Fork a child that becomes the run's own confined process: a new session; stdin from
    ``/dev/null``, stdout and stderr to the descriptor received, every other descriptor closed
    (the control socket included); its own mount, IPC and network namespaces, in which
    ``/jobs/NAME`` appears read-only at ``/job`` (but for ``results.jsonl``), ``/jobs`` is
    hidden, ``/tmp`` is a fresh size-capped tmpfs and ``/proc`` shows only its own uid's
    processes; the run's resource limits (the address space of the preloaded modules added to
    the memory limit); an empty capability bounding set; then uid and gid
    ``U`` (no capability left, ``no_new_privs`` set by bubblewrap). In the userns mode the
    child's PID and user namespaces come first (see above) and it keeps the one uid. Only then
    is the job file read, by :func:`child.run_job`. Answer ``{"op": "started", "id": N, "pid": P}``.
``{"op": "kill", "id": N, "uid": U}``
    Unless no process of ``U`` is left already, fork a helper that becomes ``U`` and sends
    ``SIGKILL`` to every process of ``U`` until none is left (``kill(-1)`` reaches exactly the
    processes of its own uid, however they detached). In the userns mode (``U`` is ``null``)
    the run's keeper kills the run's PID 1, and with it the whole PID namespace. Answer
    ``{"op": "cleaned", "id": N, "left": bool}`` when it is done.
``{"op": "ping"}``
    Answer ``{"op": "pong"}``.

When a child ends, ``{"op": "exited", "id": N, "returncode": R, "cpu": S}`` (``-signal`` when
a signal killed it, as :mod:`subprocess` reports it; ``S`` its CPU seconds; ``cleaned`` carries
the helper's). The server reaps every orphan of its children
(it is their subreaper). When the control socket closes, the server exits, and with it (the
sandbox's PID namespace ending) every process still in the sandbox.
"""

import ctypes
import json
import os
import re
import select
import signal
import socket
import sys
import time

#: Longest order, in bytes.
PACKET_BYTES = 1 << 16
#: How long the kill helper keeps trying before it reports processes left.
KILL_SECONDS = 3.0
#: Where the job folders, the results of the runs and the private /tmp of a child are.
JOBS = "/jobs"
JOB = "/job"
JOB_NAME = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")

CLONE_NEWNS = 0x00020000
CLONE_NEWIPC = 0x08000000
CLONE_NEWNET = 0x40000000
CLONE_NEWPID = 0x20000000
CLONE_NEWUSER = 0x10000000
MS_RDONLY, MS_NOSUID, MS_NODEV, MS_NOEXEC = 1, 2, 4, 8
MS_REMOUNT, MS_BIND, MS_REC, MS_PRIVATE = 32, 4096, 0x4000, 1 << 18
PR_CAPBSET_DROP, PR_SET_CHILD_SUBREAPER, PR_SET_NO_NEW_PRIVS = 24, 36, 38
PR_CAP_AMBIENT, PR_CAP_AMBIENT_CLEAR_ALL = 47, 4
#: The keeper of a userns-mode run kills the run when it receives this signal. The server keeps
#: it blocked, so that a keeper told to kill before it is ready holds the order until it is.
KILL_SIGNAL = signal.SIGUSR1
#: Modules that submissions commonly import, imported once here so that children start warm.
#: ``numpy.random`` is imported lazily by NumPy, and each child reseeds it: preloading it saves
#: that import in every child. SciPy's rotations and Shapely are what library-based submissions use.
#: The student package's modules are those the assignment notebooks' own cells import, and
#: those its entry points import on first use, even while grading (``check`` returns at once,
#: after importing ``checking``); the comparisons alone take about 17 ms to import.
PRELOAD = ("math", "json", "numpy", "numpy.random", "matplotlib", "matplotlib.pyplot",
           "autograder.student", "autograder.student.widgets", "autograder.student.animate",
           "autograder.student.checking", "autograder.student.hints",
           "autograder.student.render", "autograder.student.validation",
           "autograder.student.compare", "autograder.student.double_cover",
           "autograder.student.lerp_speed", "autograder.student.notebook_pictures",
           "autograder.student.rig", "autograder.student.view_volume",
           "scipy.spatial.transform", "shapely.geometry")

_libc = ctypes.CDLL(None, use_errno=True)


def _check(result, what):
    if result != 0:
        errno = ctypes.get_errno()
        raise OSError(errno, f"{what}: {os.strerror(errno)}")


def _mount(source, target, fstype, flags, data=None):
    encode = (lambda text: None if text is None else text.encode())
    _check(_libc.mount(encode(source), encode(target), encode(fstype), ctypes.c_ulong(flags),
                       encode(data)), f"mount {target}")


def _address_space():
    """This process's address space, in bytes (``VmSize``)."""
    with open("/proc/self/status", "rb") as handle:
        for line in handle:
            if line.startswith(b"VmSize:"):
                return int(line.split()[1]) * 1024
    return 0


def _preload():
    """Import the common modules (Agg backend for matplotlib); the names that worked."""
    loaded = []
    for name in PRELOAD:
        try:
            __import__(name)
            if name == "matplotlib":
                sys.modules["matplotlib"].use("Agg")
        except Exception:
            continue
        loaded.append(name)
    if "matplotlib.pyplot" in loaded:
        _warm_figures(sys.modules["matplotlib.pyplot"])
    return loaded


def _warm_figures(plt):
    """Make, draw and close one small figure, as a notebook's picture cell does.

    Its first figure costs a process more than the next ones (the Agg backend's import, the
    font files, the tick and legend machinery): paid here once, every child starts warm. No
    figure is left open for a child to find.
    """
    try:
        figure, axes = plt.subplots(figsize=(2, 2))
        axes.plot([0, 1], [0, 1], label="line")
        axes.add_patch(plt.Rectangle((0, 0), 1, 1, fill=False))
        axes.set_title("title")
        axes.legend()
        figure.canvas.draw()
    except Exception:
        pass
    finally:
        plt.close("all")


# -- one child --------------------------------------------------------------------------------

def _roots_under_tmp():
    """The interpreter's folders that lie under /tmp, outermost only: its prefixes and every
    folder it imports from (this runner starts with ``-S``, so a virtualenv's site-packages is
    on ``sys.path`` but not under ``sys.prefix``, which is the base interpreter's)."""
    candidates = {sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix,
                  os.path.dirname(sys.executable)}
    candidates |= {path for path in sys.path if os.path.isabs(path) and os.path.isdir(path)}
    candidates |= {os.path.realpath(path) for path in candidates}
    roots = []
    for path in sorted(candidates, key=len):
        if path.startswith("/tmp/") and not any(path.startswith(r + "/") or path == r
                                                for r in roots):
            roots.append(path)
    return roots


def _isolate(name, tmp_bytes, own_pids=False):
    """Own mount, IPC and network namespaces: the job at /job, a fresh /tmp, /jobs hidden.

    With ``own_pids``, a PID namespace too, which the next child forked enters as its PID 1;
    that child mounts its /proc (:func:`_mount_proc`).
    """
    flags = CLONE_NEWNS | CLONE_NEWIPC | CLONE_NEWNET | (CLONE_NEWPID if own_pids else 0)
    _check(_libc.unshare(flags), "unshare")
    _mount(None, "/", None, MS_REC | MS_PRIVATE)
    folder = f"{JOBS}/{name}"
    _mount(folder, JOB, None, MS_BIND)
    _mount(f"{folder}/results.jsonl", f"{JOB}/results.jsonl", None, MS_BIND)
    _mount(None, JOB, None, MS_BIND | MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV)
    _mount("tmpfs", JOBS, "tmpfs", MS_RDONLY | MS_NOSUID | MS_NODEV | MS_NOEXEC, "size=4k,mode=0755")
    # The fresh /tmp would hide an interpreter that lives under /tmp (a checkout there): keep a
    # handle on its folders, then bind them back, read-only, on top of the new /tmp.
    kept = [(path, os.open(path, os.O_PATH | os.O_DIRECTORY)) for path in _roots_under_tmp()]
    _mount("tmpfs", "/tmp", "tmpfs", MS_NOSUID | MS_NODEV, f"size={int(tmp_bytes)},mode=1777")
    for path, handle in kept:
        os.makedirs(path, mode=0o755, exist_ok=True)
        _mount(f"/proc/self/fd/{handle}", path, None, MS_BIND | MS_REC)
        _mount(None, path, None, MS_BIND | MS_REMOUNT | MS_RDONLY | MS_NOSUID | MS_NODEV)
        os.close(handle)
    if not own_pids:
        # Only its own uid's processes; "invisible" needs Linux 5.8, "2" hides their details.
        for option in ("hidepid=invisible", "hidepid=2"):
            try:
                _mount("proc", "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC, option)
                return
            except OSError:
                continue


def _mount_proc():
    """A /proc of this process's own PID namespace (it shows the run's processes only)."""
    _mount("proc", "/proc", "proc", MS_NOSUID | MS_NODEV | MS_NOEXEC)


def _write(path, text):
    with open(path, "w", encoding="ascii") as handle:
        handle.write(text)


def _own_user_namespace():
    """Enter a user namespace of the run's own, mapping the one uid and gid to themselves.

    Its processes are counted apart from other runs' by ``RLIMIT_NPROC`` (Linux 5.14 and
    later count per user namespace), and it may create no user namespace of its own. The
    fresh /proc mounted before is writable, and this process holds every capability in its new
    namespace, so it can set that namespace's limit to zero.
    """
    uid, gid = os.getuid(), os.getgid()
    _check(_libc.unshare(CLONE_NEWUSER), "unshare user")
    _write("/proc/self/setgroups", "deny")
    _write("/proc/self/uid_map", f"{uid} {uid} 1")
    _write("/proc/self/gid_map", f"{gid} {gid} 1")
    _write("/proc/sys/user/max_user_namespaces", "0")


class _CapHeader(ctypes.Structure):
    _fields_ = [("version", ctypes.c_uint32), ("pid", ctypes.c_int)]


class _CapData(ctypes.Structure):
    _fields_ = [("effective", ctypes.c_uint32), ("permitted", ctypes.c_uint32),
                ("inheritable", ctypes.c_uint32)]


def _drop_capabilities():
    """Empty every capability set (bounding, ambient, effective, permitted, inheritable).

    A change of uid empties most of them for root's children, but not the inheritable set;
    a userns-mode child keeps its uid. Both call this. ``no_new_privs`` keeps them from coming back through an ``execve``.
    """
    cap = 0
    while _libc.prctl(PR_CAPBSET_DROP, cap, 0, 0, 0) == 0:
        cap += 1
    _check(_libc.prctl(PR_CAP_AMBIENT, PR_CAP_AMBIENT_CLEAR_ALL, 0, 0, 0), "prctl ambient")
    header = _CapHeader(0x20080522, 0)  # _LINUX_CAPABILITY_VERSION_3: two words per set
    data = (_CapData * 2)()
    _check(_libc.capset(ctypes.byref(header), data), "capset")
    _check(_libc.prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0), "prctl no_new_privs")


def _keep(pid):
    """The keeper of a userns-mode run: wait for its PID 1, kill it when told; never returns.

    It exits as the run did (``128 + signal`` when a signal ended it), so that the server's
    report reads as for a root-mode child. It holds none of the run's output pipe.
    """
    null = os.open("/dev/null", os.O_RDWR)
    for fd in (0, 1, 2):
        os.dup2(null, fd)
    os.close(null)
    alive = [pid]  # emptied once reaped, so that a late order never signals a reused pid

    def kill(signum, frame):
        for target in alive:
            os.kill(target, signal.SIGKILL)

    signal.signal(KILL_SIGNAL, kill)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, [KILL_SIGNAL])
    code = 0
    try:
        _, status = os.waitpid(pid, 0)
        alive.clear()
        code = os.waitstatus_to_exitcode(status)
    finally:
        os._exit(128 - code if code < 0 else code)


def _become(uid, gid):
    """Drop every capability for good: empty bounding set, then the run's uid and gid."""
    cap = 0
    while _libc.prctl(PR_CAPBSET_DROP, cap, 0, 0, 0) == 0:
        cap += 1
    os.setgroups([])
    os.setresgid(gid, gid, gid)
    os.setresuid(uid, uid, uid)
    if os.getresuid() != (uid, uid, uid) or os.getresgid() != (gid, gid, gid):
        raise OSError("could not drop privileges")


def _child(order, out_fd, control, here, child_module, limits_module, preload_bytes, userns):
    """The forked child: confine it, then run the job. Never returns."""
    try:
        os.setsid()
        signal.set_wakeup_fd(-1)
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        control.detach()
        null = os.open("/dev/null", os.O_RDONLY)
        os.dup2(null, 0)
        os.dup2(out_fd, 1)
        os.dup2(out_fd, 2)
        # Nothing of the server's survives: not its control socket, not its wake-up pipe.
        os.closerange(3, 1 << 20)
        name, uid = str(order["job"]), order["uid"]
        if not JOB_NAME.match(name) or (uid is not None) == userns or (
                not userns and (not isinstance(uid, int) or uid <= 0)):
            raise ValueError("a malformed order")
        fields = {k: v for k, v in order["limits"].items()
                  if k in limits_module.Limits.__dataclass_fields__}
        # The preloaded modules are the server's, not the submission's: its memory budget is
        # on top of them, as a fresh child's is on top of the interpreter and NumPy.
        fields["memory_bytes"] = int(fields.get("memory_bytes", 1 << 30)) + preload_bytes
        limits = limits_module.Limits(**fields)
        if userns:
            _isolate(name, limits.tmp_bytes, own_pids=True)
            pid = os.fork()
            if pid != 0:
                _keep(pid)
            # PID 1 of the run's own namespace, in a session of its own (so that a signal to
            # "its process group" cannot reach the keeper).
            os.setsid()
            _mount_proc()
            _own_user_namespace()
            limits_module.apply_rlimits(limits)
            _drop_capabilities()
        else:
            _isolate(name, limits.tmp_bytes)
            limits_module.apply_rlimits(limits)
            _become(uid, uid)
            # The change of uid empties the effective and permitted sets, not the inheritable.
            _drop_capabilities()
        signal.pthread_sigmask(signal.SIG_UNBLOCK, [KILL_SIGNAL])
        if "numpy" in sys.modules:
            # Forked children would otherwise share the server's random state.
            sys.modules["numpy"].random.seed()
        with open(f"{JOB}/job.json", encoding="utf-8") as handle:
            job = json.load(handle)
        if job.get("drop_to"):
            raise ValueError("a fork server job must not ask to drop privileges again")
        child_module.run_job(job, here)
    except BaseException as exc:  # the child's own failure: say so on its output
        try:
            os.write(2, f"the fork server could not start the run: {exc!r}\n".encode())
        finally:
            os._exit(121)
    os._exit(0)


def _uid_pids(uid, me):
    """Processes (zombies included) whose real uid is ``uid``, but ``me``."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == me:
            continue
        try:
            with open(f"/proc/{entry}/status", "rb") as handle:
                for line in handle:
                    if line.startswith(b"Uid:"):
                        if int(line.split()[1]) == uid:
                            found.append(int(entry))
                        break
        except (OSError, ValueError, IndexError):
            continue
    return found


def _killer(uid):
    """The kill helper: as ``uid``, ``kill(-1, SIGKILL)`` until no process of ``uid`` is left.

    ``kill(-1)`` reaches every process the caller may signal, which for an unprivileged uid is
    exactly its own; the server reaps them (it is their parent or subreaper).
    """
    try:
        _become(uid, uid)
        me = os.getpid()
        deadline = time.monotonic() + KILL_SECONDS
        while True:
            try:
                os.kill(-1, signal.SIGKILL)
            except ProcessLookupError:
                pass
            if not _uid_pids(uid, me):
                os._exit(0)
            if time.monotonic() > deadline:
                os._exit(1)
            time.sleep(0.002)
    except BaseException:
        os._exit(2)


# -- the server -------------------------------------------------------------------------------

def _may_nest_user_namespaces():
    """Whether a child of this server can make a user namespace of its own (userns mode)."""
    pid = os.fork()
    if pid == 0:
        os._exit(0 if _libc.unshare(CLONE_NEWUSER) == 0 else 1)
    _, status = os.waitpid(pid, 0)
    return os.waitstatus_to_exitcode(status) == 0


def main(argv):
    config = json.loads(argv[1])
    userns = bool(config.get("userns"))
    here = os.path.dirname(os.path.abspath(__file__))
    sys.path[:0] = [here]
    try:
        import child as child_module
        import limits as limits_module
    finally:
        sys.path.remove(here)
    # The runner's modules are not the submission's business (nor are their usual names).
    sys.modules["_rotkit_child"] = sys.modules.pop("child")
    sys.modules["_rotkit_limits"] = sys.modules.pop("limits")
    child_module.enter(config, here)  # the runner's wire, and with it NumPy, as in a fresh child
    before = _address_space()
    loaded = _preload()
    preload_bytes = max(0, _address_space() - before)
    import gc

    gc.collect()
    gc.freeze()  # the imported objects stay shared between children, copy-on-write
    _check(_libc.prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0), "prctl")
    signal.pthread_sigmask(signal.SIG_BLOCK, [KILL_SIGNAL])
    control = socket.socket(fileno=int(config["control_fd"]))
    wake_r, wake_w = os.pipe2(os.O_NONBLOCK | os.O_CLOEXEC)
    signal.set_wakeup_fd(wake_w)
    signal.signal(signal.SIGCHLD, lambda signum, frame: None)
    children, helpers = {}, {}
    #: userns mode: the keeper of each run by its id, and the keepers told to kill.
    keepers, killing = {}, {}

    def send(message):
        control.send(json.dumps(message).encode())

    def reap():
        while True:
            try:
                pid, status, usage = os.wait4(-1, os.WNOHANG)
            except ChildProcessError:
                return
            if pid == 0:
                return
            cpu = usage.ru_utime + usage.ru_stime
            if pid in children:
                ident = children.pop(pid)
                keepers.pop(ident, None)
                send({"op": "exited", "id": ident, "cpu": cpu,
                      "returncode": os.waitstatus_to_exitcode(status)})
            if pid in killing:
                send({"op": "cleaned", "id": killing.pop(pid), "cpu": 0.0, "left": False})
            elif pid in helpers:
                send({"op": "cleaned", "id": helpers.pop(pid), "cpu": cpu,
                      "left": os.waitstatus_to_exitcode(status) != 0})

    if userns and not _may_nest_user_namespaces():
        send({"op": "hello", "error": "a child cannot create a user namespace of its own here"})
        os._exit(1)
    send({"op": "hello", "preloaded": loaded, "preload_bytes": preload_bytes})
    while True:
        ready, _, _ = select.select([control, wake_r], [], [])
        if wake_r in ready:
            try:
                while os.read(wake_r, 4096):
                    pass
            except BlockingIOError:
                pass
        reap()
        if control not in ready:
            continue
        message, fds, _, _ = socket.recv_fds(control, PACKET_BYTES, 2)
        if not message:
            os._exit(0)  # the grader is gone: so is the sandbox, with everything in it
        try:
            order = json.loads(message)
            op = order["op"]
        except (ValueError, KeyError, TypeError):
            for fd in fds:
                os.close(fd)
            continue
        if op != "spawn" or len(fds) != 1:
            for fd in fds:
                os.close(fd)
            fds = []
        if op == "spawn" and fds:
            sys.stdout.flush()
            pid = os.fork()
            if pid == 0:
                _child(order, fds[0], control, here, child_module, limits_module,
                       preload_bytes, userns)
            os.close(fds[0])
            children[pid] = order["id"]
            keepers[order["id"]] = pid
            send({"op": "started", "id": order["id"], "pid": pid})
        elif op == "kill" and userns:
            reap()
            keeper = keepers.get(order.get("id"))
            if keeper is None:
                # The run's PID 1 has ended, and with it everything in its namespace.
                send({"op": "cleaned", "id": order.get("id"), "cpu": 0.0, "left": False})
                continue
            killing[keeper] = order["id"]
            try:
                os.kill(keeper, KILL_SIGNAL)
            except ProcessLookupError:
                pass  # already gone: reap() reports it
        elif op == "kill" and isinstance(order.get("uid"), int) and order["uid"] > 0:
            reap()
            if not _uid_pids(order["uid"], os.getpid()):
                # Nothing of the uid is left (the usual end of a run): no helper is needed.
                send({"op": "cleaned", "id": order["id"], "cpu": 0.0, "left": False})
                continue
            pid = os.fork()
            if pid == 0:
                control.detach()
                os.closerange(3, 1 << 20)
                _killer(int(order["uid"]))
            helpers[pid] = order["id"]
        elif op == "ping":
            send({"op": "pong"})


if __name__ == "__main__":
    main(sys.argv)
