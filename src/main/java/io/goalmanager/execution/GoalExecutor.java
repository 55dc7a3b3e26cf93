package io.goalmanager.execution;

import org.apache.logging.log4j.LogManager;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Executor;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.LockSupport;

/**
 * The platform threads goals and async blocks run on.
 *
 * <ul>
 * <li><b>Core workers</b> (as many as cores, at least 2) take tasks back to back; an idle worker
 * spins a moment before it parks, so a stream of goals does not pay a thread wake-up each; after
 * eight spins in a row that found nothing, idle workers park at once (but one idle turn in 16
 * spins again), so goals at a steady trickle do not pay a spinning core.</li>
 * <li><b>Blocked workers</b> (sleeping, joining, waiting for a lock or a primitive) let spare
 * workers start while tasks wait, at most as many as are blocked, so that 2,000 sleeping goals do
 * not queue behind each other. Spares end after two idle seconds.</li>
 * <li><b>Compute-bound workers</b>: a scheduler thread ({@code NAME-ticker}, awake only while tasks
 * wait or turns are taken) marks a worker that has run one task for a time slice
 * ({@link #SLICE_MILLIS} ms) without blocking, while tasks wait for a thread, as compute-bound;
 * it then no longer counts as a core worker, and a spare starts for the waiting task. So a goal
 * in {@code while (true) { }} delays others by about one slice, not for ever. Compute-bound
 * workers take turns: at most {@code turns} of them (as many as core workers) run at once, the
 * others wait at their next safe point ({@link #awaitTurn()}, a script's checkpoint) in arrival
 * order, each turn lasting a slice. The tasks themselves pay nothing for this: the scheduler asks
 * a {@link GoalThreads.Preemptible} task to look ({@code requestSafePoint()}) only when its turn
 * is over, or at once when more than {@code turns} are running.</li>
 * <li><b>The bound</b>: at most {@code maxWorkers} threads in all (running, blocked, compute-bound).
 * Beyond it, new tasks wait in the queue, in order, until a thread is free.</li>
 * </ul>
 *
 * Threads are named {@code NAME-N}, have a large stack (deep recursion in scripts), and all end on
 * {@link #close()}. An error thrown by a task (even a {@link VirtualMachineError}) never kills its
 * worker.
 */
public final class GoalExecutor implements GoalThreads {
    /** How long a task may compute without blocking while others wait for a thread; also the length of a turn. */
    public static final long SLICE_MILLIS = 10;
    static final long SLICE_NANOS = TimeUnit.MILLISECONDS.toNanos(SLICE_MILLIS);
    static final long TICK_NANOS = SLICE_NANOS / 2;
    private static final long SPARE_IDLE_NANOS = TimeUnit.SECONDS.toNanos(2);
    private static final int SPINS = 200;
    // spins that found no task in a row before idle workers stop spinning (but one idle in PROBE_EVERY)
    private static final int SPIN_CREDIT = 8;
    private static final int PROBE_EVERY = 16;
    static final VarHandle STATE;

    static {
        try {
            STATE = MethodHandles.lookup().findVarHandle(Worker.class, "state", long.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    final String name;
    private final int coreWorkers;
    private final int maxWorkers;
    final int turns;
    final long stackSize;
    /** The waiting tasks, with their count (offers and takes, each side's on a line of its own). */
    final TaskQueue queue = new TaskQueue();
    /** What the idle workers write (on a line of its own: {@link #execute} reads it per task). */
    private final Spinners spinners = new Spinners(SPIN_CREDIT);
    private final ParkedWorkers parked = new ParkedWorkers();
    /**
     * The wake-up handed to a caller's {@code wakeUp}. The worker it wakes wakes the next when it
     * finds tasks left beside its own, and so on, so that a burst of long tasks still spreads over
     * the parked workers.
     */
    final HeldWakeUp heldWake = new HeldWakeUp(() -> {
        if (spinners.spinning == 0) {
            wakeWorker(true);
        }
    });
    final List<Worker> threads = new ArrayList<>();
    // guarded by this
    private int workers;
    private int blocked;
    private int starting;
    private int serial;
    /** Workers marked compute-bound (running or waiting for a turn). */
    int sliced;
    /** Compute-bound workers running (not waiting for a turn). */
    int turnHolders;
    final ArrayDeque<Worker> turnQueue = new ArrayDeque<>();
    /** The scheduler thread: slices compute-bound workers, passes turns on, starts spares. */
    private final Ticker ticker = new Ticker(this);
    private boolean threadLimitLogged;
    volatile boolean closed;

    /**
     * @param name        thread name prefix
     * @param coreWorkers workers kept even when idle; also how many compute-bound tasks run at once
     * @param maxWorkers  upper bound of workers (core plus spares)
     * @param stackSize   bytes of stack per worker
     */
    public GoalExecutor(String name, int coreWorkers, int maxWorkers, long stackSize) {
        this.name = name;
        this.coreWorkers = Math.max(1, coreWorkers);
        this.maxWorkers = Math.max(this.coreWorkers, maxWorkers);
        this.turns = this.coreWorkers;
        this.stackSize = stackSize;
    }

    @Override
    public Kind kind() {
        return Kind.PLATFORM;
    }

    @Override
    public void execute(Runnable task) {
        if (!enqueue(task)) {
            wakeWorker(false);
        }
    }

    @Override
    public void execute(Runnable task, Executor wakeUp) {
        if (enqueue(task) || heldWake.isHeld()) {
            return; // the wake-up handed to wakeUp before does for this task too
        }
        if (ticker.thread == null) {
            wakeWorker(false); // no worker yet, and no ticker to do a dropped wake-up
            return;
        }
        heldWake.handTo(wakeUp);
    }

    /**
     * Wakes a parked worker, one that passes the wake-up on in turn when {@code passOn}; false when
     * none is parked.
     */
    private boolean wakeParked(boolean passOn) {
        Worker w = parked.claimFirst();
        if (w == null) {
            return false;
        }
        if (passOn) {
            w.passOn = true;
        }
        LockSupport.unpark(w);
        return true;
    }

    /** Queues a task; true when a spinning worker takes it (no wake-up needed). */
    private boolean enqueue(Runnable task) {
        if (closed) {
            throw new RejectedExecutionException(name + " is closed");
        }
        queue.offer(task);
        if (ticker.parked) {
            ticker.wake(); // it watches how long the running tasks take while this one waits
        }
        return spinners.spinning > 0;
    }

    /** Wakes a parked worker for a queued task ({@link #wakeParked}), or starts one when too few can run. */
    private void wakeWorker(boolean passOn) {
        if (wakeParked(passOn)) {
            return;
        }
        synchronized (this) {
            if (runnable() < coreWorkers && workers < maxWorkers && !closed) {
                startWorker(); // too few runnable workers: the others are blocked or compute-bound (or none yet)
            }
        }
    }

    /** Workers that count as running for the core (guarded by this). */
    private int runnable() {
        return workers - blocked - sliced;
    }

    private static Worker current(GoalExecutor pool) {
        Thread t = Thread.currentThread();
        return t instanceof Worker && ((Worker) t).pool == pool ? (Worker) t : null;
    }

    /**
     * Tells the pool that the calling worker is about to block; a spare worker takes waiting tasks
     * meanwhile. Must be paired with {@link #endBlocking()}. A no-op on other threads.
     */
    @Override
    public void beginBlocking() {
        Worker w = current(this);
        if (w == null) {
            return;
        }
        synchronized (this) {
            unslice(w, System.nanoTime()); // a task that blocks is not compute-bound
            w.blocking = true;
            blocked++;
            // Start spares for the waiting tasks, at most as many as are blocked now: when every
            // task blocks (2,000 sleeping goals) the pool doubles quickly; short tasks start none.
            int start = Math.min(waiting(), Math.min(blocked, maxWorkers - workers));
            for (int i = 0; i < start && !closed; i++) {
                if (!startWorker()) {
                    break;
                }
            }
        }
    }

    @Override
    public void endBlocking() {
        Worker w = current(this);
        if (w == null) {
            return;
        }
        synchronized (this) {
            blocked--;
            w.blocking = false;
            w.newRun(); // computing again from now: a fresh slice
        }
    }

    /** Tasks queued that no starting, parked or spinning worker is about to take (guarded by this). */
    int waiting() {
        return queue.size() - starting - parked.size() - spinners.spinning;
    }

    /** Starts a worker (guarded by this); false when the thread could not be made. */
    private boolean startWorker() {
        Worker w = reserveWorker();
        return w != null && launch(w);
    }

    /** A worker counted as starting, not started yet (guarded by this); null without memory for it. */
    Worker reserveWorker() {
        Worker w;
        try {
            w = new Worker(this, name + "-" + (serial + 1));
            threads.add(w);
        } catch (OutOfMemoryError e) {
            return null; // tasks wait for a free worker
        }
        serial++;
        workers++;
        starting++;
        if (ticker.thread == null) {
            ticker.start();
        }
        return w;
    }

    /** Starts a reserved worker (with or without the lock); false, and uncounted, when the system refuses. */
    boolean launch(Worker w) {
        try {
            w.start();
            return true;
        } catch (OutOfMemoryError | InternalError e) {
            // the system refuses more threads: tasks wait for a free one (the ticker tries again)
            synchronized (this) {
                threads.remove(w);
                workers--;
                starting--;
                if (!threadLimitLogged) {
                    threadLimitLogged = true;
                    LogManager.getLogger(GoalExecutor.class).warn("{}: cannot start another thread ({} running): {}",
                            name, workers, e.toString());
                }
            }
            return false;
        }
    }

    /** Polls the queue for a moment before the worker parks: the next task, or null. */
    private Runnable spin() {
        Runnable t = null;
        spinners.add(1);
        try {
            for (int i = 0; i < SPINS && t == null; i++) {
                Thread.onSpinWait();
                t = queue.poll();
            }
        } finally {
            spinners.add(-1);
        }
        return t;
    }

    /** The next task, or null when the worker should end (closed, or an idle spare). */
    Runnable take(Worker w) {
        if (w.fresh) {
            w.fresh = false;
            synchronized (this) {
                starting--;
            }
        }
        while (!closed) {
            Runnable t = queue.poll();
            if (t != null) {
                if (w.passOn) {
                    w.passOn = false;
                    if (!queue.isEmpty() && spinners.spinning == 0) {
                        wakeParked(true); // more of the burst left: the next parked worker takes some
                    }
                }
                return t;
            }
            Spinners s = spinners;
            if (s.credit > 0 || ++s.idleTurns % PROBE_EVERY == 0) {
                t = spin();
                if (t != null) {
                    s.credit = SPIN_CREDIT;
                    return t;
                }
                if (s.credit > 0) {
                    s.credit--;
                }
            }
            boolean spare;
            synchronized (this) {
                spare = workers > coreWorkers;
            }
            ParkedWorkers.Entry stay = parked.push(w);
            // re-check after announcing ourselves: a task offered just before is not lost
            t = queue.poll();
            if (t != null) {
                stay.withdraw(); // if a waker claimed us meanwhile, its unpark only makes a later park return early
                return t;
            }
            if (closed) {
                stay.withdraw();
                return null;
            }
            long start = System.nanoTime();
            if (spare) {
                LockSupport.parkNanos(this, SPARE_IDLE_NANOS);
            } else {
                LockSupport.park(this);
            }
            boolean stillParked = stay.withdraw();
            if (spare && stillParked && System.nanoTime() - start >= SPARE_IDLE_NANOS && queue.isEmpty()) {
                synchronized (this) {
                    if (workers > coreWorkers) {
                        return null; // an idle spare ends
                    }
                }
            }
        }
        return null;
    }

    /** After a task: the worker is idle; a compute-bound mark ends with the task. */
    void endRun(Worker w) {
        w.current = null;
        w.done++;
        long s = (long) STATE.getAndSet(w, 0L);
        if ((s & Worker.SLICED) != 0) {
            synchronized (this) {
                release(w, System.nanoTime());
            }
        }
    }

    /** Clears the compute-bound mark of a running worker (guarded by this). */
    private void unslice(Worker w, long now) {
        long s = w.state;
        if ((s & Worker.SLICED) != 0) {
            w.state = s & ~Worker.SLICED;
            release(w, now);
        }
    }

    /** Accounting for a worker that stops being compute-bound (guarded by this). */
    private void release(Worker w, long now) {
        sliced--;
        if (!w.overdue) {
            turnHolders--; // it was running: a worker waiting for a turn cannot end or block
        }
        w.overdue = false;
        w.turnRequested = false;
        grantTurns(now);
    }

    void grantTurns(long now) {
        while (turnHolders < turns && !turnQueue.isEmpty()) {
            Worker next = turnQueue.pollFirst();
            next.waitingTurn = false;
            next.turnStart = now;
            turnHolders++;
            LockSupport.unpark(next);
        }
    }

    @Override
    public boolean turnRequested() {
        Worker w = current(this);
        return w != null && w.turnRequested;
    }

    @Override
    public void awaitTurn() throws InterruptedException {
        Worker w = current(this);
        if (w == null || !w.turnRequested) {
            return;
        }
        synchronized (this) {
            w.turnRequested = false;
            if ((w.state & Worker.SLICED) == 0) {
                return;
            }
            if (!w.overdue) {
                turnHolders--;
            }
            w.overdue = false;
            w.waitingTurn = true;
            turnQueue.addLast(w);
            grantTurns(System.nanoTime());
        }
        if (ticker.parked) {
            ticker.wake(); // only the ticker hands the turns on when none was free
        }
        boolean interrupted = false;
        try {
            while (true) {
                synchronized (this) {
                    if (!w.waitingTurn) {
                        return;
                    }
                }
                if (closed || Thread.interrupted()) {
                    interrupted = true;
                    return;
                }
                LockSupport.park(this);
            }
        } finally {
            synchronized (this) {
                if (w.waitingTurn) {
                    // interrupted (a cancel, a timeout): it runs again at once to see what happened
                    turnQueue.remove(w);
                    w.waitingTurn = false;
                    w.turnStart = System.nanoTime();
                    turnHolders++;
                }
            }
            if (interrupted) {
                throw new InterruptedException();
            }
        }
    }

    /**
     * How many spares may start for waiting tasks now (guarded by this): as many as make the
     * runnable workers as many as cores. Not more: a waiting task shows that it computes only by
     * computing for a slice, and more threads doing so at once crowd the processors (this thread
     * included) and get through a queue of busy goals later, not sooner (measured: 40 busy goals
     * ahead of a quick one, 1.0 s against 1.4 s with four per core and 2.1 s when doubling).
     */
    int spareRoom() {
        return Math.max(0, Math.min(coreWorkers - runnable(), maxWorkers - workers));
    }

    void exit(Worker w) {
        synchronized (this) {
            workers--;
            threads.remove(w);
            notifyAll();
        }
    }

    /** Number of live worker threads. */
    @Override
    public synchronized int getWorkerCount() {
        return workers;
    }

    /** Stops taking tasks, interrupts the workers and waits (bounded) for them to end. */
    @Override
    public void close() {
        List<Thread> copy;
        synchronized (this) {
            closed = true;
            copy = new ArrayList<>(threads);
            if (ticker.thread != null) {
                copy.add(ticker.thread);
            }
        }
        queue.clear();
        for (Thread t : copy) {
            LockSupport.unpark(t);
            t.interrupt();
        }
        long deadline = System.currentTimeMillis() + 5_000;
        for (Thread t : copy) {
            try {
                long left = deadline - System.currentTimeMillis();
                if (left > 0) {
                    t.join(left);
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
        }
    }

    /** Waits until every worker has ended (after close), up to {@code timeout}. */
    @Override
    public boolean awaitTermination(long timeout, TimeUnit unit) throws InterruptedException {
        long deadline = System.nanoTime() + unit.toNanos(timeout);
        synchronized (this) {
            while (workers > 0) {
                long left = TimeUnit.NANOSECONDS.toMillis(deadline - System.nanoTime());
                if (left <= 0) {
                    return false;
                }
                wait(left);
            }
            return true;
        }
    }
}
