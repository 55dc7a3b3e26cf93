package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The solutions of a query the fact store answers alone, bounded as a Prolog query's are. Found
 * in two steps: {@link #prepare} under the belief's read lock picks the functor's index; a long
 * answer (more than {@link #MANY} candidates) is then read by {@link #finish} after the lock is let
 * go, from the index shared copy-on-write meanwhile, so that writers never wait for it (a writer
 * of that functor copies the pages it writes instead). A short one is read at once, under the lock.
 */
final class StoreAnswer {
    /** Candidates above which an answer is read without the lock (sharing costs a writer a page or two). */
    static final int MANY = 1_024;

    private final FunctorIndex idx;
    /** The candidates (null for none or a ground question): made once, valid while the index does not change. */
    private final FunctorIndex.Cursor candidates;
    private final Pattern pattern;
    private final List<Variable> keys;
    private final int max;
    private final int bound;
    /** The solutions read under the lock; null while a long answer waits, its index shared, for {@link #finish}. */
    private List<Map<Variable, Symbol>> done;

    private StoreAnswer(FunctorIndex idx, FunctorIndex.Cursor candidates, Pattern pattern,
                        List<Variable> keys, int max, int bound) {
        this.idx = idx;
        this.candidates = candidates;
        this.pattern = pattern;
        this.keys = keys;
        this.max = max;
        this.bound = bound;
    }

    /**
     * Starts answering {@code q} (normalized; its variables {@code keys}) from {@code store}: at most
     * {@code max} solutions, and an error past {@code bound}. Caller holds the belief's read lock.
     */
    static StoreAnswer prepare(FactStore store, Term q, List<Variable> keys, int max, int bound) {
        FunctorIndex idx = store.indexOf(q);
        FunctorIndex.Cursor c = idx == null || q.isGround() ? null : idx.cursor(q);
        // a shared index never changes, so the cursor made now stays valid after the lock is let go
        boolean many = c != null && c.size() > MANY;
        StoreAnswer a = new StoreAnswer(idx, c, new Pattern(q), keys, max, bound);
        if (many) {
            idx.share();
        } else {
            a.done = a.read();
        }
        return a;
    }

    /** The solutions; {@code query} as asked, for the message when there are too many. After the lock is let go. */
    List<Map<Variable, Symbol>> finish(Term query) {
        List<Map<Variable, Symbol>> out = done;
        if (out == null) {
            try {
                out = read();
            } finally {
                idx.release();
            }
        }
        if (out.size() > bound) {
            throw new BeliefException("query " + query + " has more than " + bound + " solutions");
        }
        return out;
    }

    private List<Map<Variable, Symbol>> read() {
        Term q = pattern.term();
        if (idx == null) {
            return new ArrayList<>(0);
        }
        if (q.isGround()) {
            List<Map<Variable, Symbol>> one = new ArrayList<>(1);
            if (idx.contains(q)) {
                one.add(new HashMap<>(2));
            }
            return one;
        }
        int[] slots = new int[keys.size()];
        for (int i = 0; i < slots.length; i++) {
            slots[i] = pattern.slotOf((Variable) keys.get(i).untyped());
        }
        // one past the bound: enough to tell that there are too many
        int limit = (int) Math.min(max, bound + 1L);
        FunctorIndex.Cursor c = candidates;
        KeyPattern k = new KeyPattern(pattern);
        List<Map<Variable, Symbol>> out = new ArrayList<>(Math.min(c.size(), 16));
        Symbol[] values = new Symbol[pattern.slotCount()];
        for (int id = c.next(); id >= 0; id = c.next()) {
            if (k.match(idx.key(id), values)) {
                Map<Variable, Symbol> m = new HashMap<>(keys.size() * 2);
                for (int i = 0; i < slots.length; i++) {
                    m.put(keys.get(i), values[slots[i]]);
                }
                out.add(m);
                if (out.size() >= limit) {
                    break;
                }
            }
        }
        return out;
    }
}
