package io.goalmanager.belief;

import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.util.List;

/**
 * The arguments of a ground fact as one flat byte string, and the hashes the fact store files
 * facts under.
 *
 * <p>Why bytes: checking that a stored fact equals a probe by {@link Term#equals} walks the stored
 * term, its argument list, each argument, its name and the name's characters, five objects that
 * are all out of cache once a belief holds 100,000 facts. A short key fits in the fact table's
 * slot ({@link FactTable}), so the check costs no memory access beyond the slot itself.
 *
 * <p>The encoding is injective: each argument is a tag ({@code S} symbol, {@code Y} typed symbol,
 * {@code T} compound), its name's length in characters, its characters (one byte below 0x80, two
 * below 0x800, three otherwise, as in UTF-8 but surrogates one by one), then for a compound its
 * arity and arguments. Numbers and strings are symbols whose names the belief has made canonical.
 */
final class FactKey {
    private static final byte SYMBOL = 'S';
    private static final byte TYPED = 'Y';
    private static final byte COMPOUND = 'T';

    private FactKey() {
    }

    // ------------------------------------------------------------------ hashes

    /** The hash of one argument: the argument index's key (collisions only add candidates). */
    static int argHash(Symbol a) {
        return a.hashCode();
    }

    /** The hash of a whole fact of a known functor: a mix of its arguments' hashes. */
    static int hash(List<Symbol> args) {
        int h = 0x2545F491;
        for (int i = 0; i < args.size(); i++) {
            h = Integer.rotateLeft((h ^ argHash(args.get(i))) * 0x9E3779B1, 13);
        }
        return h;
    }

    /** The table slot for a hash in a table of {@code 1 << bits} slots (Fibonacci hashing). */
    static int home(int hash, int bits) {
        return (hash * 0x9E3779B1) >>> (32 - bits);
    }

    /**
     * For backward-shift deletion in a linear-probing table: true when an entry at slot {@code j}
     * whose home is {@code home} must stay, because its home lies cyclically in {@code (hole, j]}
     * (moving it to the hole would put it before its home).
     */
    static boolean staysPast(int hole, int home, int j) {
        return hole <= j ? (hole < home && home <= j) : (hole < home || home <= j);
    }

    // ------------------------------------------------------------------ encoding

    /** The key of a fact's (ground, canonical) arguments. */
    static byte[] encode(List<Symbol> args) {
        int n = 0;
        for (int i = 0; i < args.size(); i++) {
            n += length(args.get(i));
        }
        byte[] out = new byte[n];
        int at = 0;
        for (int i = 0; i < args.size(); i++) {
            at = write(args.get(i), out, at);
        }
        return out;
    }

    private static int length(Symbol s) {
        if (s instanceof Term) {
            Term t = (Term) s;
            int n = 1 + textLength(t.getName()) + varintLength(t.size());
            for (Symbol a : t.getArgs()) {
                n += length(a);
            }
            return n;
        }
        if (s.hasType()) {
            return 1 + textLength(s.getName()) + textLength(s.getType());
        }
        return 1 + textLength(s.getName());
    }

    private static int write(Symbol s, byte[] out, int at) {
        if (s instanceof Term) {
            Term t = (Term) s;
            out[at++] = COMPOUND;
            at = writeText(t.getName(), out, at);
            at = writeVarint(t.size(), out, at);
            for (Symbol a : t.getArgs()) {
                at = write(a, out, at);
            }
            return at;
        }
        if (s.hasType()) {
            out[at++] = TYPED;
            at = writeText(s.getName(), out, at);
            return writeText(s.getType(), out, at);
        }
        out[at++] = SYMBOL;
        return writeText(s.getName(), out, at);
    }

    // ------------------------------------------------------------------ text

    private static int textLength(String s) {
        int n = varintLength(s.length());
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            n += c < 0x80 ? 1 : c < 0x800 ? 2 : 3;
        }
        return n;
    }

    private static int writeText(String s, byte[] out, int at) {
        at = writeVarint(s.length(), out, at);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c < 0x80) {
                out[at++] = (byte) c;
            } else if (c < 0x800) {
                out[at++] = (byte) (0xC0 | (c >> 6));
                out[at++] = (byte) (0x80 | (c & 0x3F));
            } else {
                out[at++] = (byte) (0xE0 | (c >> 12));
                out[at++] = (byte) (0x80 | ((c >> 6) & 0x3F));
                out[at++] = (byte) (0x80 | (c & 0x3F));
            }
        }
        return at;
    }

    private static int varintLength(int v) {
        int n = 1;
        while ((v >>>= 7) != 0) {
            n++;
        }
        return n;
    }

    private static int writeVarint(int v, byte[] out, int at) {
        while ((v & ~0x7F) != 0) {
            out[at++] = (byte) (0x80 | (v & 0x7F));
            v >>>= 7;
        }
        out[at++] = (byte) v;
        return at;
    }
}
