package io.goalmanager.fol;

/** Character classes shared by the FOL parser and the canonical printer. */
final class Lexing {
    private Lexing() {
    }

    static boolean isNameStart(char c) {
        return Character.isLetter(c) || c == '_';
    }

    static boolean isNamePart(char c) {
        return Character.isLetterOrDigit(c) || c == '_';
    }

    /** A plain identifier: printed and parsed without quotes. */
    static boolean isPlainName(String s) {
        if (s.isEmpty() || !isNameStart(s.charAt(0))) {
            return false;
        }
        for (int i = 1; i < s.length(); i++) {
            if (!isNamePart(s.charAt(i))) {
                return false;
            }
        }
        return true;
    }

    /** An integer or decimal number, optionally signed, optionally with an exponent. */
    static boolean isNumber(String s) {
        int n = s.length();
        int i = 0;
        if (i < n && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
            i++;
        }
        int digits = 0;
        while (i < n && Character.isDigit(s.charAt(i))) {
            i++;
            digits++;
        }
        if (i < n && s.charAt(i) == '.') {
            i++;
            int frac = 0;
            while (i < n && Character.isDigit(s.charAt(i))) {
                i++;
                frac++;
            }
            if (frac == 0) {
                return false;
            }
            digits += frac;
        }
        if (digits == 0) {
            return false;
        }
        if (i < n && (s.charAt(i) == 'e' || s.charAt(i) == 'E')) {
            i++;
            if (i < n && (s.charAt(i) == '-' || s.charAt(i) == '+')) {
                i++;
            }
            int exp = 0;
            while (i < n && Character.isDigit(s.charAt(i))) {
                i++;
                exp++;
            }
            if (exp == 0) {
                return false;
            }
        }
        return i == n;
    }

    /**
     * A constant's name as text the parser reads back as the same constant: quoted unless plain and
     * not spelled like a Prolog-style variable ({@code A}, {@code _x} would read back as variables).
     */
    static String quoteConstant(String s) {
        if (!s.isEmpty() && (Character.isUpperCase(s.charAt(0)) || s.charAt(0) == '_')) {
            return quote(s);
        }
        return quoteIfNeeded(s);
    }

    /** A functor name or constant, quoted unless it is a plain identifier or a number. */
    static String quoteIfNeeded(String s) {
        if (isPlainName(s) || isNumber(s)) {
            return s;
        }
        return quote(s);
    }

    private static String quote(String s) {
        StringBuilder sb = new StringBuilder(s.length() + 2).append('"');
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c == '"' || c == '\\') {
                sb.append('\\');
            }
            sb.append(c);
        }
        return sb.append('"').toString();
    }
}
