"""A watchdog for skills that never return: a budget of CPU time for a frame's skill hooks.

A skill stuck in a loop would hold its thread forever: a headless run hangs (and Ctrl-C cannot
reach a worker), the live page freezes and ignores Pause. The frame loop arms a :class:`Budget`
around the skills' part of every frame (``run``, ``evaluate``, ``update``); one daemon thread
watches every armed budget and, when one runs out, raises :class:`SkillOverrun` inside the
thread that armed it (CPython's ``PyThreadState_SetAsyncExc``: delivered at the next bytecode,
so a loop in Python stops; code inside a C call stops when the call returns). The frame loop
catches it like any error of the skill: the robot is stopped, the error reported, the run goes
on.

The budget is the CPU time of the thread that armed it, so a machine under load, which slows the
wall clock's frame but not the skills' own work, never stops a skill (a seeded run stays the same
run; where Python cannot read another thread's CPU clock, macOS, the budget is wall clock). A
skill that waits without working (on a lock, a socket) is stopped by a wall-clock
backstop, ``WALL_FACTOR`` times the budget. Arming and disarming cost a counter and a lock a frame
(no clock is read); the watcher wakes ten times a second and starts a frame's clocks when it first
sees it armed, so a budget may run up to one wake (0.1 s) longer.
"""

from __future__ import annotations

import ctypes
import functools
import os
import threading
import time
import weakref

__all__ = ["WALL_FACTOR", "Budget", "SkillOverrun"]

_POLL_S = 0.1
_thread_clock = getattr(time, "pthread_getcpuclockid", None)  # Linux and most Unixes; not macOS
WALL_FACTOR = 10.0  # the wall-clock backstop: this many times the CPU budget


class SkillOverrun(Exception):
    """A frame's skills ran longer than their budget (a skill that never returns?)."""

    def __init__(self, *args: object) -> None:  # raised as a class, by the watcher: no arguments
        said = args or ("the frame's skills ran past their budget of CPU time: a skill that never returns?",)
        super().__init__(*said)


class Budget:
    """CPU seconds the skills of one frame may take, on the thread that arms it."""

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds
        self._thread_id = 0
        self._armed = 0  # which arming this is (0: not armed)
        self._arms = 0
        self._fired = False
        self._watched = False
        self._lock = threading.Lock()
        # The watcher's: the arming it saw first, and the thread's CPU time and the wall clock then.
        self._seen = 0
        self._cpu_start = 0.0
        self._wall_start = 0.0

    def arm(self) -> None:
        """Start the budget for this thread (call before the frame's skill hooks)."""
        self._thread_id = threading.get_ident()
        self._fired = False
        self._arms += 1
        self._armed = self._arms
        if not self._watched:
            _watcher().watch(self)
            self._watched = True

    def disarm(self) -> None:
        """Stop the budget (after the hooks); a SkillOverrun fired but not yet delivered is taken back."""
        lock = self._lock
        lock.acquire()  # not ``with``: a third of the cost, once a frame
        try:
            self._armed = 0
            if self._fired:
                _set_async_exc(self._thread_id, None)
                self._fired = False
        finally:
            lock.release()

    def _check(self, wall: float) -> None:
        """The watcher's look: start the clocks of an arming seen for the first time, or expire it."""
        with self._lock:
            armed = self._armed
            if not armed or self._fired:
                return
            if _thread_clock is None:  # no clock of another thread's CPU time here (macOS): the wall clock
                cpu = wall
            else:
                try:
                    cpu = time.clock_gettime(_thread_clock(self._thread_id))
                except (OSError, ValueError):  # the thread is gone
                    return
            if armed != self._seen:
                self._seen, self._cpu_start, self._wall_start = armed, cpu, wall
                return
            if cpu - self._cpu_start >= self.seconds or wall - self._wall_start >= self.seconds * WALL_FACTOR:
                self._fired = True
                self._armed = 0
                _set_async_exc(self._thread_id, SkillOverrun)


def _set_async_exc(thread_id: int, exc: type[BaseException] | None) -> None:
    ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(thread_id), ctypes.py_object(exc) if exc else None)


class _Watcher:
    """The one daemon thread that expires budgets (those of dropped sessions are forgotten)."""

    def __init__(self) -> None:
        self._budgets: weakref.WeakSet[Budget] = weakref.WeakSet()
        self._lock = threading.Lock()
        threading.Thread(target=self._run, name="workbench-skill-watchdog", daemon=True).start()

    def watch(self, budget: Budget) -> None:
        with self._lock:
            self._budgets.add(budget)

    def _run(self) -> None:
        while True:
            time.sleep(_POLL_S)
            now = time.monotonic()
            with self._lock:
                budgets = list(self._budgets)
            for budget in budgets:
                if budget._armed:
                    budget._check(now)
            del budgets


@functools.cache
def _watcher() -> _Watcher:
    return _Watcher()


# A forked worker inherits the parent's watcher but not its thread: it starts its own.
os.register_at_fork(after_in_child=_watcher.cache_clear)
