package io.goalmanager.service;

import io.goalmanager.fol.Fol;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Predicate;

/** Predicates sent by clients: parsed, or a 400 that says what and where. */
final class Predicates {
    private Predicates() {
    }

    /** Parses {@code text}; {@code what} names it in the message ({@code field "goal"}, {@code query}). */
    static Predicate parse(String text, String what) {
        try {
            return Fol.parsePredicate(text);
        } catch (FolParseException e) {
            throw ApiError.badRequest(what + ": " + e.getMessage());
        }
    }
}
