package io.goalmanager.belief;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.locks.Condition;
import java.util.concurrent.locks.Lock;
import java.util.concurrent.locks.ReentrantReadWriteLock;

/**
 * The write side of a belief's read-write lock (and the read side's taking for a question), with
 * two additions for the questions that are asked most (a ground precondition):
 *
 * <ul>
 * <li>A <b>change count</b>, odd while a change holds the lock: a question may read the store
 * without any lock and keep its answer only when the count was even before and unchanged after
 * ({@link #stamp()}, {@link #validate(long)}; the idea of {@code StampedLock}'s optimistic read,
 * kept beside a reentrant lock). Two goal threads' questions then neither park behind an effect
 * nor bounce the read lock's counter between their cores.</li>
 * <li>{@link #lock()} <b>tries for a moment before it parks</b>, and so does a question's read lock
 * ({@link #lockQuestion()}): a change holds the lock for well under a microsecond, while a park and
 * its wake-up cost tens of microseconds and the waker a system call.</li>
 * </ul>
 *
 * Reentrant: the count moves only when the outermost hold begins and ends. No conditions.
 */
final class ChangeLock implements Lock {
    /** Tries before parking: a few microseconds, several times a change's hold. */
    private static final int SPINS = 100;
    /** Looks at a held write lock before a question parks behind it: a few microseconds. */
    private static final int READ_SPINS = 200;
    private static final VarHandle COUNT;

    static {
        try {
            COUNT = MethodHandles.lookup().findVarHandle(ChangeLock.class, "count", long.class);
        } catch (ReflectiveOperationException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    private final ReentrantReadWriteLock rw;
    private final ReentrantReadWriteLock.WriteLock write;
    /** Odd while a change holds the lock; written only by the holder. */
    private volatile long count;

    ChangeLock(ReentrantReadWriteLock rw) {
        this.rw = rw;
        this.write = rw.writeLock();
    }

    /** The change count before an optimistic read; usable only when even (no change under way). */
    long stamp() {
        return count;
    }

    /** True when no change began or ended since {@code stamp} (which must have been even). */
    boolean validate(long stamp) {
        VarHandle.acquireFence(); // the reads before stay before the count's second read
        return count == stamp;
    }

    /**
     * The read lock for a question (released with the read lock's {@code unlock}): while a change
     * holds the write lock it waits spinning, not parked behind it; then it asks the read lock as
     * usual, so that writers waiting in its queue still go first.
     */
    void lockQuestion() {
        for (int i = 0; i < READ_SPINS && rw.isWriteLocked(); i++) {
            Thread.onSpinWait();
        }
        rw.readLock().lock();
    }

    private void entered() {
        if (rw.getWriteHoldCount() == 1) {
            COUNT.getAndAdd(this, 1L); // a full fence: the change's writes come after the odd count
        }
    }

    @Override
    public void lock() {
        for (int i = 0; i < SPINS; i++) {
            if (write.tryLock()) {
                entered();
                return;
            }
            Thread.onSpinWait();
        }
        write.lock();
        entered();
    }

    @Override
    public void lockInterruptibly() throws InterruptedException {
        write.lockInterruptibly();
        entered();
    }

    @Override
    public boolean tryLock() {
        if (write.tryLock()) {
            entered();
            return true;
        }
        return false;
    }

    @Override
    public boolean tryLock(long time, TimeUnit unit) throws InterruptedException {
        if (write.tryLock(time, unit)) {
            entered();
            return true;
        }
        return false;
    }

    @Override
    public void unlock() {
        if (rw.getWriteHoldCount() == 1) {
            count = count + 1; // even again, published before the lock is
        }
        write.unlock();
    }

    /** Unsupported: a condition's wait would give the lock up without ending the change. */
    @Override
    public Condition newCondition() {
        throw new UnsupportedOperationException("a belief's change lock has no conditions");
    }
}
