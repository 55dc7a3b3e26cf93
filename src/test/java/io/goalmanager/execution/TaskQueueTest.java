package io.goalmanager.execution;

import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicBoolean;

import static org.assertj.core.api.Assertions.assertThat;

class TaskQueueTest {

    /** A task that only carries who offered it and its number among that producer's. */
    private record Item(int producer, int seq) implements Runnable {
        @Override
        public void run() {
        }
    }

    @Test
    void keepsTheOrderAndCountsBothSides() {
        TaskQueue q = new TaskQueue();
        assertThat(q.isEmpty()).isTrue();
        assertThat(q.poll()).isNull();
        for (int i = 0; i < 5; i++) {
            q.offer(new Item(0, i));
        }
        assertThat(q.isEmpty()).isFalse();
        assertThat(q.size()).isEqualTo(5);
        assertThat(((Item) q.poll()).seq()).isEqualTo(0);
        assertThat(((Item) q.poll()).seq()).isEqualTo(1);
        assertThat(q.size()).isEqualTo(3);
        q.clear();
        assertThat(q.isEmpty()).isTrue();
        assertThat(q.size()).isZero();
        q.offer(new Item(0, 9));
        assertThat(((Item) q.poll()).seq()).isEqualTo(9);
        assertThat(q.poll()).isNull();
    }

    @Test
    void manyProducersAndConsumersLoseAndRepeatNothingAndKeepEachProducersOrder() throws Exception {
        TaskQueue q = new TaskQueue();
        int producers = 3;
        int consumers = 3;
        int perProducer = 200_000;
        CountDownLatch start = new CountDownLatch(1);
        AtomicBoolean producing = new AtomicBoolean(true);
        List<Thread> threads = new ArrayList<>();
        for (int p = 0; p < producers; p++) {
            int id = p;
            threads.add(new Thread(() -> {
                await(start);
                for (int i = 0; i < perProducer; i++) {
                    q.offer(new Item(id, i));
                }
            }, "tq-producer-" + p));
        }
        // what each consumer took, per producer, in the order it took them
        int[][][] taken = new int[consumers][producers][];
        int[][] counts = new int[consumers][producers];
        for (int c = 0; c < consumers; c++) {
            int id = c;
            for (int p = 0; p < producers; p++) {
                taken[c][p] = new int[perProducer];
            }
            threads.add(new Thread(() -> {
                await(start);
                while (true) {
                    Runnable t = q.poll();
                    if (t == null) {
                        if (!producing.get() && q.isEmpty()) {
                            return;
                        }
                        Thread.onSpinWait();
                        continue;
                    }
                    Item item = (Item) t;
                    taken[id][item.producer()][counts[id][item.producer()]++] = item.seq();
                }
            }, "tq-consumer-" + c));
        }
        threads.forEach(Thread::start);
        start.countDown();
        for (int p = 0; p < producers; p++) {
            threads.get(p).join(60_000);
        }
        producing.set(false);
        for (Thread t : threads) {
            t.join(60_000);
            assertThat(t.isAlive()).as(t.getName()).isFalse();
        }
        for (int p = 0; p < producers; p++) {
            boolean[] seen = new boolean[perProducer];
            int total = 0;
            for (int c = 0; c < consumers; c++) {
                int last = -1;
                for (int i = 0; i < counts[c][p]; i++) {
                    int seq = taken[c][p][i];
                    // a consumer sees one producer's tasks in the order they were offered
                    assertThat(seq).as("consumer %d, producer %d", c, p).isGreaterThan(last);
                    last = seq;
                    assertThat(seen[seq]).as("taken twice: %d/%d", p, seq).isFalse();
                    seen[seq] = true;
                    total++;
                }
            }
            assertThat(total).as("producer %d's tasks taken", p).isEqualTo(perProducer);
        }
        assertThat(q.isEmpty()).isTrue();
        assertThat(q.size()).isZero();
    }

    private static void await(CountDownLatch latch) {
        try {
            latch.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
