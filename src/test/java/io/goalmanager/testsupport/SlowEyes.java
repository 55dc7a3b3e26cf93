package io.goalmanager.testsupport;

import io.goalmanager.annotations.Action;
import io.goalmanager.annotations.Observes;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/** Observers that take their time (until released) or throw. */
public class SlowEyes {
    public final CountDownLatch looking = new CountDownLatch(1);
    public final CountDownLatch release = new CountDownLatch(1);

    /** Sees {@code inspected(X)} hold for every X, once released. */
    @Action
    @Observes({"inspected(?x)"})
    public List<Map<Variable, Symbol>> inspect(Term query) throws InterruptedException {
        looking.countDown();
        if (!release.await(10, TimeUnit.SECONDS)) {
            throw new IllegalStateException("never released");
        }
        List<Map<Variable, Symbol>> out = new ArrayList<>();
        out.add(new HashMap<>());
        return out;
    }

    @Action
    @Observes({"fragile(?x)"})
    public List<Map<Variable, Symbol>> lookFragile(Term query) {
        throw new IllegalStateException("camera broken");
    }
}
