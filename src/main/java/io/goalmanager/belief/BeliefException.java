package io.goalmanager.belief;

/** A Prolog theory or query the belief cannot accept; the message says where and why. */
public class BeliefException extends RuntimeException {
    public BeliefException(String message) {
        super(message);
    }

    public BeliefException(String message, Throwable cause) {
        super(message, cause);
    }
}
