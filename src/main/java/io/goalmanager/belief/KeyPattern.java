package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.Arrays;
import java.util.List;

/**
 * A {@link Pattern} matched against stored fact keys ({@link FactKey}) without decoding them: a
 * bound argument is compared as bytes, and only the values of the pattern's variables are decoded.
 * So {@code at(cup3, ?where)} checks {@code cup3} in the record and builds one symbol.
 *
 * <p>An argument that is a compound with variables inside is matched on the decoded fact, by the
 * pattern itself.
 */
final class KeyPattern {
    private static final int ANONYMOUS = -1;
    private static final int BOUND = -2;

    private final Pattern pattern;
    private final String name;
    private final int arity;
    /** Per argument: the bound value's encoding, or null. */
    private final byte[][] bound;
    /** Per argument: the variable's slot, {@link #ANONYMOUS} or {@link #BOUND}. */
    private final int[] slot;
    /** True when an argument is a compound with variables inside (then the whole fact is decoded). */
    private final boolean nested;
    private final boolean anyVariable;

    KeyPattern(Pattern pattern) {
        this.pattern = pattern;
        Term t = pattern.term();
        this.name = t.getName();
        List<Symbol> args = t.getArgs();
        this.arity = args.size();
        this.bound = new byte[arity][];
        this.slot = new int[arity];
        boolean n = false;
        boolean v = false;
        for (int i = 0; i < arity; i++) {
            Symbol a = args.get(i);
            if (a.isGround()) {
                bound[i] = FactKey.encodeArg(a);
                slot[i] = BOUND;
            } else if (a.isVariable()) {
                slot[i] = Terms.isAnonymous(a) ? ANONYMOUS : pattern.slotOf((io.goalmanager.fol.Variable) a);
                v |= slot[i] >= 0;
            } else {
                n = true;
            }
        }
        this.nested = n;
        this.anyVariable = v;
    }

    Pattern pattern() {
        return pattern;
    }

    /** Matches a stored key; on success {@code values} holds the bindings by slot. */
    boolean match(byte[] key, Symbol[] values) {
        if (nested) {
            return pattern.match(FactKey.decode(name, arity, key), values);
        }
        int at = 0;
        for (int i = 0; i < arity; i++) {
            int end = FactKey.skip(key, at);
            byte[] b = bound[i];
            if (b != null && !Arrays.equals(key, at, end, b, 0, b.length)) {
                return false;
            }
            at = end;
        }
        if (!anyVariable) {
            return true;
        }
        Arrays.fill(values, null);
        at = 0;
        for (int i = 0; i < arity; i++) {
            int s = slot[i];
            if (s >= 0) {
                Symbol v = FactKey.readArg(key, at);
                if (values[s] == null) {
                    values[s] = v;
                } else if (!values[s].equals(v)) {
                    return false;
                }
            }
            at = FactKey.skip(key, at);
        }
        return true;
    }
}
