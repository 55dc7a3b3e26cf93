package io.goalmanager.editor;

import javax.swing.SwingUtilities;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;

/**
 * Hands items offered on any thread to the event dispatch thread in batches: a burst of events
 * (a goal changing the state a thousand times) becomes a few calls, not a flooded event queue.
 * Offering is quick and never blocks, as Goal Manager listeners must be.
 */
final class EdtQueue<T> {
    private final ConcurrentLinkedQueue<T> items = new ConcurrentLinkedQueue<>();
    private final AtomicBoolean scheduled = new AtomicBoolean();
    private final Consumer<List<T>> sink;
    private volatile boolean closed;

    /** @param sink called on the event dispatch thread with the items offered since its last call */
    EdtQueue(Consumer<List<T>> sink) {
        this.sink = sink;
    }

    /** Queues an item (any thread); ignored once closed. */
    void offer(T item) {
        if (closed) {
            return;
        }
        items.add(item);
        if (scheduled.compareAndSet(false, true)) {
            SwingUtilities.invokeLater(this::drain);
        }
    }

    private void drain() {
        scheduled.set(false);
        List<T> batch = new ArrayList<>();
        for (T t; (t = items.poll()) != null; ) {
            batch.add(t);
        }
        if (!batch.isEmpty() && !closed) {
            sink.accept(batch);
        }
    }

    /** Drops what is queued and ignores later offers. */
    void close() {
        closed = true;
        items.clear();
    }
}
