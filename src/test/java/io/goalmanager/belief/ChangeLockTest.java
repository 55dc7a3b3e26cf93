package io.goalmanager.belief;

import org.junit.jupiter.api.Test;

import java.util.concurrent.locks.ReentrantReadWriteLock;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class ChangeLockTest {
    @Test
    void aStampIsValidOnlyUntilAChangeBegins() {
        ChangeLock lock = new ChangeLock(new ReentrantReadWriteLock());
        long stamp = lock.stamp();
        assertThat(stamp & 1).isZero();
        assertThat(lock.validate(stamp)).isTrue();
        lock.lock();
        try {
            assertThat(lock.stamp() & 1).as("odd while a change holds it").isOne();
            assertThat(lock.validate(stamp)).isFalse();
        } finally {
            lock.unlock();
        }
        assertThat(lock.validate(stamp)).as("a change came and went").isFalse();
        assertThat(lock.stamp() & 1).isZero();
    }

    @Test
    void reentryMovesTheCountOnlyAtTheOutermostHold() {
        ReentrantReadWriteLock rw = new ReentrantReadWriteLock();
        ChangeLock lock = new ChangeLock(rw);
        long before = lock.stamp();
        lock.lock();
        long held = lock.stamp();
        assertThat(lock.tryLock()).isTrue();
        lock.lock();
        assertThat(lock.stamp()).isEqualTo(held);
        lock.unlock();
        lock.unlock();
        assertThat(lock.stamp()).as("still held once").isEqualTo(held);
        assertThat(rw.isWriteLocked()).isTrue();
        lock.unlock();
        assertThat(rw.isWriteLocked()).isFalse();
        assertThat(lock.stamp()).isEqualTo(before + 2);
    }

    @Test
    void hasNoConditions() {
        ChangeLock lock = new ChangeLock(new ReentrantReadWriteLock());
        assertThatThrownBy(lock::newCondition).isInstanceOf(UnsupportedOperationException.class);
    }
}
