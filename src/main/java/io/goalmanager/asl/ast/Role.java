package io.goalmanager.asl.ast;

/**
 * A role (argument or return value) of an action: {@code java.lang.String ?who = "world"}.
 *
 * @param name         with its prefix: {@code ?who} ({@code ?actor} is implicit, never listed)
 * @param type         the declared Java type
 * @param semanticType the FOL type of {@code ?obj:physobj}, or null
 * @param defaultValue the default when the caller omits it, or null
 */
public record Role(String name, TypeRef type, String semanticType, Expr defaultValue) {
    public boolean hasDefault() {
        return defaultValue != null;
    }
}
