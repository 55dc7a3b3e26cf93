package io.goalmanager.service;

/**
 * What a request's headers say of its body: the {@code Content-Length} it declares (as sent), whether
 * it is chunked, and whether the client sends it only when asked ({@code Expect: 100-continue}).
 */
record BodyFraming(String contentLength, boolean chunked, boolean expectsContinue) {

    /** True when the request carries a body (a Content-Length above 0, or chunked). */
    boolean present() {
        return chunked || contentLength != null && !contentLength.trim().equals("0");
    }

    /** True when the body is declared to be at most {@code max} bytes, or there is none (chunked: false). */
    boolean atMost(int max) {
        if (!chunked && contentLength == null) {
            return true;
        }
        long n = declared();
        return n >= 0 && n <= max;
    }

    /** The declared length; -1 when chunked, undeclared or {@link #malformed()}. */
    long declared() {
        if (chunked || contentLength == null) {
            return -1;
        }
        try {
            long n = Long.parseLong(contentLength.trim());
            return n < 0 ? -1 : n;
        } catch (NumberFormatException e) {
            return -1;
        }
    }

    /** True when a Content-Length is given (without chunking) that is not a length. */
    boolean malformed() {
        return !chunked && contentLength != null && declared() < 0;
    }
}
