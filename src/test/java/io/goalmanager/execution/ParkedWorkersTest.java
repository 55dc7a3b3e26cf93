package io.goalmanager.execution;

import org.junit.jupiter.api.Test;

import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;

class ParkedWorkersTest {
    private final GoalExecutor pool = new GoalExecutor("pw", 2, 2, 1 << 16);

    @Test
    void claimsTheNewestParkedWorkerFirstAndSkipsWithdrawnOnes() {
        ParkedWorkers p = new ParkedWorkers();
        Worker a = new Worker(pool, "pw-a");
        Worker b = new Worker(pool, "pw-b");
        Worker c = new Worker(pool, "pw-c");
        p.push(a);
        ParkedWorkers.Entry bStay = p.push(b);
        p.push(c);
        assertThat(p.size()).isEqualTo(3);
        assertThat(bStay.withdraw()).isTrue(); // b found a task by itself
        assertThat(p.size()).isEqualTo(2);
        assertThat(p.claimFirst()).isSameAs(c);
        assertThat(p.claimFirst()).isSameAs(a);
        assertThat(p.claimFirst()).isNull();
        assertThat(bStay.withdraw()).as("an entry is claimed once").isFalse();
    }

    @Test
    void aClaimedWorkerCannotAlsoWithdrawItsStay() {
        ParkedWorkers p = new ParkedWorkers();
        Worker a = new Worker(pool, "pw-a");
        ParkedWorkers.Entry stay = p.push(a);
        assertThat(p.claimFirst()).isSameAs(a);
        assertThat(stay.withdraw()).as("the waker owns the wake-up").isFalse();
    }

    @Test
    void everyStayIsClaimedExactlyOnceUnderConcurrentPushesClaimsAndWithdrawals() throws Exception {
        ParkedWorkers p = new ParkedWorkers();
        int threads = 4;
        int rounds = 20_000;
        AtomicInteger claims = new AtomicInteger();
        AtomicInteger withdrawals = new AtomicInteger();
        ConcurrentHashMap<Worker, Boolean> workers = new ConcurrentHashMap<>();
        CountDownLatch done = new CountDownLatch(threads * 2);
        for (int i = 0; i < threads; i++) {
            Worker w = new Worker(pool, "pw-" + i);
            workers.put(w, true);
            new Thread(() -> {
                for (int r = 0; r < rounds; r++) {
                    ParkedWorkers.Entry e = p.push(w);
                    if (r % 3 == 0 && e.withdraw()) {
                        withdrawals.incrementAndGet();
                    }
                }
                done.countDown();
            }, "pw-pusher-" + i).start();
            new Thread(() -> {
                for (int r = 0; r < rounds; r++) {
                    Worker got = p.claimFirst();
                    if (got != null) {
                        assertThat(workers).containsKey(got);
                        claims.incrementAndGet();
                    }
                }
                done.countDown();
            }, "pw-claimer-" + i).start();
        }
        done.await();
        int left = p.size();
        while (p.claimFirst() != null) {
            claims.incrementAndGet();
        }
        assertThat(claims.get() + withdrawals.get()).isEqualTo(threads * rounds);
        assertThat(p.size()).isZero();
    }
}
