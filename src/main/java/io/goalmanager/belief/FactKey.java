package io.goalmanager.belief;

import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;

import java.nio.charset.StandardCharsets;
import java.util.List;

/**
 * The arguments of a ground fact as one flat byte string: the only form in which the fact store
 * keeps a fact (it keeps no {@link Term}), and the hashes it files facts under.
 *
 * <p>Why bytes: a stored {@code Term} is five to eight objects (term, argument list, symbols, their
 * names and the names' bytes). At a million facts every one of them is a cache miss when a fact
 * is compared or read, and every fact asserted is an object graph that survives young
 * collections and is later old garbage the collector must find. A key of up to 24 bytes sits in
 * three {@code long}s of the fact's record ({@link FactTable}); a query decodes only the values it
 * returns.
 *
 * <p>The encoding, argument after argument, is prefix-free (so zero padding cannot make two keys
 * of one functor equal): a header byte, then the bytes of text, where text is a string's
 * characters one by one (one byte below 0x80, two below 0x800, three otherwise, as in UTF-8 but
 * surrogates one by one):
 * <ul>
 *   <li>{@code 0x00-0xEF}: a symbol whose name takes that many bytes, which follow;</li>
 *   <li>{@link #LONG_SYMBOL}: a symbol, its name's byte length (varint), the bytes;</li>
 *   <li>{@link #TYPED}: a typed symbol: name and type, each as length and bytes;</li>
 *   <li>{@link #COMPOUND}: a compound term: name as length and bytes, the arity (varint), the
 *       arguments.</li>
 * </ul>
 * {@code 0xFF} never starts a key: a record whose first word is {@link #OVERFLOW} holds a key
 * longer than 24 bytes beside it. Numbers and strings are symbols whose names the belief has
 * made canonical; stored facts are untyped, compounds are {@link Predicate}s, as
 * {@link Terms#normalize} makes them.
 */
final class FactKey {
    /** Bytes of a key held in a record's three words. */
    static final int INLINE = 24;
    /** The first word of a record (or probe) whose key is longer than {@link #INLINE}. */
    static final long OVERFLOW = 0xFF;

    private static final int SHORT_MAX = 0xEF;
    private static final int LONG_SYMBOL = 0xF0;
    private static final int TYPED = 0xF1;
    private static final int COMPOUND = 0xF2;

    private FactKey() {
    }

    // ------------------------------------------------------------------ hashes

    /** The hash of one argument: the argument index's key (collisions only add candidates). */
    static int argHash(Symbol a) {
        return a.hashCode();
    }

    /** The hash of a whole fact of a known functor: a mix of its arguments' hashes. */
    static int hash(List<Symbol> args) {
        int h = SEED;
        for (int i = 0; i < args.size(); i++) {
            h = mix(h, argHash(args.get(i)));
        }
        return h;
    }

    private static final int SEED = 0x2545F491;

    private static int mix(int h, int argHash) {
        return Integer.rotateLeft((h ^ argHash) * 0x9E3779B1, 13);
    }

    /**
     * The home slot of a hash in a table of {@code capacity} slots: the hash is mixed (Fibonacci
     * hashing) and mapped by multiplication, so capacities need not be powers of two.
     */
    static int home(int hash, int capacity) {
        return (int) (((hash * 0x9E3779B1) & 0xFFFFFFFFL) * capacity >>> 32);
    }

    /**
     * For backward-shift deletion in a linear-probing table: true when an entry at slot {@code j}
     * whose home is {@code home} must stay, because its home lies cyclically in {@code (hole, j]}
     * (moving it to the hole would put it before its home).
     */
    static boolean staysPast(int hole, int home, int j) {
        return hole <= j ? (hole < home && home <= j) : (hole < home || home <= j);
    }

    // ------------------------------------------------------------------ probes

    /**
     * A fact being looked for, added or removed: its hash and key, as the three words a record
     * holds ({@code bytes} is set, and the words are {@link #OVERFLOW}, 0, 0, when the key is longer).
     * Made per call: the JIT keeps it in registers when the call is inlined.
     */
    static final class Probe {
        int hash;
        /** {@link #argHash} of the first two arguments (0 where there is none). */
        int h0;
        int h1;
        long w0;
        long w1;
        long w2;
        byte[] bytes;

        Probe(List<Symbol> args) {
            if (!packAscii(args)) {
                hash = hash(args);
                h0 = args.isEmpty() ? 0 : FactKey.argHash(args.get(0));
                h1 = args.size() < 2 ? 0 : FactKey.argHash(args.get(1));
                byte[] key = encode(args);
                if (key.length > INLINE) {
                    bytes = key;
                    w0 = OVERFLOW;
                    w1 = 0;
                    w2 = 0;
                } else {
                    w0 = word(key, 0);
                    w1 = word(key, 1);
                    w2 = word(key, 2);
                }
            }
        }

        boolean isLong() {
            return bytes != null;
        }

        /** The {@link FactKey#argHash} of argument {@code i} of {@code args} (the probe's own). */
        int argHash(int i, List<Symbol> args) {
            return i == 0 ? h0 : i == 1 ? h1 : FactKey.argHash(args.get(i));
        }

        /**
         * The usual case, without an intermediate array: plain symbols with ASCII names that fit in
         * 24 bytes, written straight into the words, and hashed in the same pass over the
         * characters (the same values as {@link FactKey#hash} and {@link FactKey#argHash}, which
         * would read each name a second time). False (fields unspecified) for anything else.
         */
        private boolean packAscii(List<Symbol> args) {
            long acc = 0;
            int at = 0;
            int h = SEED;
            for (int i = 0; i < args.size(); i++) {
                Symbol s = args.get(i);
                if (s.getClass() != Symbol.class || s.hasType()) {
                    return false;
                }
                String name = s.getName();
                int n = name.length();
                if (at + 1 + n > INLINE) {
                    return false;
                }
                int sh = 0;
                acc |= (long) n << ((at & 7) << 3);
                if ((++at & 7) == 0) {
                    store(at, acc);
                    acc = 0;
                }
                for (int c = 0; c < n; c++) {
                    char ch = name.charAt(c);
                    if (ch >= 0x80) {
                        return false;
                    }
                    sh = 31 * sh + ch;
                    acc |= (long) ch << ((at & 7) << 3);
                    if ((++at & 7) == 0) {
                        store(at, acc);
                        acc = 0;
                    }
                }
                // an untyped symbol's hashCode: its name's (String.hashCode over the chars), times 31
                int ah = sh * 31;
                if (i == 0) {
                    h0 = ah;
                } else if (i == 1) {
                    h1 = ah;
                }
                h = mix(h, ah);
            }
            if ((at & 7) != 0) {
                store(at + 8, acc);
            }
            hash = h;
            return true;
        }

        /** Sets the word that ends before byte {@code end} (a multiple of 8, 8 to 24). */
        private void store(int end, long v) {
            switch (end >>> 3) {
                case 1 -> w0 = v;
                case 2 -> w1 = v;
                default -> w2 = v;
            }
        }
    }

    /** Word {@code w} (0-2) of a key of at most 24 bytes, little endian, zero padded. */
    private static long word(byte[] key, int w) {
        long v = 0;
        for (int b = Math.min(8, key.length - w * 8) - 1; b >= 0; b--) {
            v = (v << 8) | (key[w * 8 + b] & 0xFF);
        }
        return v;
    }

    // ------------------------------------------------------------------ encoding

    /** The key of a fact's (ground, canonical) arguments. */
    static byte[] encode(List<Symbol> args) {
        int n = 0;
        for (int i = 0; i < args.size(); i++) {
            n += length(args.get(i));
        }
        return encode(args, n);
    }

    /** The encoding of one argument on its own (what it contributes to a key). */
    static byte[] encodeArg(Symbol arg) {
        byte[] out = new byte[length(arg)];
        write(arg, out, 0);
        return out;
    }

    private static byte[] encode(List<Symbol> args, int n) {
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
            int n = 1 + textWithLength(t.getName()) + varintLength(t.size());
            for (Symbol a : t.getArgs()) {
                n += length(a);
            }
            return n;
        }
        if (s.hasType()) {
            return 1 + textWithLength(s.getName()) + textWithLength(s.getType());
        }
        int t = textLength(s.getName());
        return t <= SHORT_MAX ? 1 + t : 1 + varintLength(t) + t;
    }

    private static int write(Symbol s, byte[] out, int at) {
        if (s instanceof Term) {
            Term t = (Term) s;
            out[at++] = (byte) COMPOUND;
            at = writeTextWithLength(t.getName(), out, at);
            at = writeVarint(t.size(), out, at);
            for (Symbol a : t.getArgs()) {
                at = write(a, out, at);
            }
            return at;
        }
        if (s.hasType()) {
            out[at++] = (byte) TYPED;
            at = writeTextWithLength(s.getName(), out, at);
            return writeTextWithLength(s.getType(), out, at);
        }
        int t = textLength(s.getName());
        if (t <= SHORT_MAX) {
            out[at++] = (byte) t;
            return writeText(s.getName(), out, at);
        }
        out[at++] = (byte) LONG_SYMBOL;
        return writeTextWithLength(s.getName(), out, at);
    }

    // ------------------------------------------------------------------ decoding

    /** The fact {@code name(args)} whose arguments' key is {@code key}. */
    static Term decode(String name, int arity, byte[] key) {
        Symbol[] args = new Symbol[arity];
        int[] at = {0};
        for (int i = 0; i < arity; i++) {
            args[i] = read(key, at);
        }
        return new Predicate(name, args);
    }

    /** The argument starting at {@code at}: decoded, and the position after it ({@link #skip}). */
    static Symbol readArg(byte[] key, int at) {
        return read(key, new int[] {at});
    }

    /** The position just after the argument that starts at {@code at}. */
    static int skip(byte[] key, int at) {
        int h = key[at++] & 0xFF;
        if (h <= SHORT_MAX) {
            return at + h;
        }
        switch (h) {
            case LONG_SYMBOL:
                return skipText(key, at);
            case TYPED:
                return skipText(key, skipText(key, at));
            case COMPOUND: {
                at = skipText(key, at);
                int[] pos = {at};
                int arity = readVarint(key, pos);
                at = pos[0];
                for (int i = 0; i < arity; i++) {
                    at = skip(key, at);
                }
                return at;
            }
            default:
                throw new IllegalStateException("not a fact key: header " + h);
        }
    }

    private static Symbol read(byte[] key, int[] pos) {
        int at = pos[0];
        int h = key[at++] & 0xFF;
        if (h <= SHORT_MAX) {
            pos[0] = at + h;
            return new Symbol(text(key, at, h));
        }
        pos[0] = at;
        switch (h) {
            case LONG_SYMBOL:
                return new Symbol(readText(key, pos));
            case TYPED: {
                String name = readText(key, pos);
                return new Symbol(name, readText(key, pos));
            }
            case COMPOUND: {
                String name = readText(key, pos);
                int arity = readVarint(key, pos);
                Symbol[] args = new Symbol[arity];
                for (int i = 0; i < arity; i++) {
                    args[i] = read(key, pos);
                }
                return new Predicate(name, args);
            }
            default:
                throw new IllegalStateException("not a fact key: header " + h);
        }
    }

    private static String readText(byte[] key, int[] pos) {
        int n = readVarint(key, pos);
        String s = text(key, pos[0], n);
        pos[0] += n;
        return s;
    }

    private static int skipText(byte[] key, int at) {
        int[] pos = {at};
        int n = readVarint(key, pos);
        return pos[0] + n;
    }

    /** The string whose text is {@code n} bytes at {@code at}. */
    private static String text(byte[] key, int at, int n) {
        boolean ascii = true;
        for (int i = at; i < at + n; i++) {
            if (key[i] < 0) {
                ascii = false;
                break;
            }
        }
        if (ascii) {
            return new String(key, at, n, StandardCharsets.ISO_8859_1);
        }
        StringBuilder sb = new StringBuilder(n);
        int end = at + n;
        while (at < end) {
            int b = key[at++] & 0xFF;
            if (b < 0x80) {
                sb.append((char) b);
            } else if (b < 0xE0) {
                sb.append((char) (((b & 0x1F) << 6) | (key[at++] & 0x3F)));
            } else {
                int c = ((b & 0x0F) << 12) | ((key[at++] & 0x3F) << 6);
                sb.append((char) (c | (key[at++] & 0x3F)));
            }
        }
        return sb.toString();
    }

    // ------------------------------------------------------------------ text

    private static int textLength(String s) {
        int n = s.length();
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c >= 0x80) {
                n += c < 0x800 ? 1 : 2;
            }
        }
        return n;
    }

    private static int textWithLength(String s) {
        int t = textLength(s);
        return varintLength(t) + t;
    }

    private static int writeTextWithLength(String s, byte[] out, int at) {
        return writeText(s, out, writeVarint(textLength(s), out, at));
    }

    private static int writeText(String s, byte[] out, int at) {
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

    private static int readVarint(byte[] key, int[] pos) {
        int at = pos[0];
        int v = 0;
        int shift = 0;
        while (true) {
            int b = key[at++] & 0xFF;
            v |= (b & 0x7F) << shift;
            if (b < 0x80) {
                break;
            }
            shift += 7;
        }
        pos[0] = at;
        return v;
    }
}
