package io.goalmanager;

import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.lang.ArchRule;
import com.tngtech.archunit.library.Architectures.LayeredArchitecture;
import com.tngtech.archunit.library.dependencies.SliceAssignment;
import com.tngtech.archunit.library.dependencies.SliceIdentifier;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import static com.tngtech.archunit.library.Architectures.layeredArchitecture;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

/**
 * The layers of docs/architecture.md as ArchUnit rules: each level may use only the levels below
 * it, layers on one level do not use each other, and no two packages depend on each other
 * (directly or round a cycle). Keep this table and the one in the docs the same.
 */
final class Layers {
    /** Bottom up; each entry is one level, its layers by name and package pattern. */
    static final List<Map<String, String>> LEVELS = List.of(
            level("fol", "io.goalmanager.fol..", "annotations", "io.goalmanager.annotations.."),
            level("belief", "io.goalmanager.belief..", "asl.ast", "io.goalmanager.asl.ast.."),
            level("state", "io.goalmanager.state.."),
            level("db", "io.goalmanager.db.."),
            level("action", "io.goalmanager.action.."),
            level("asl", "io.goalmanager.asl"),
            level("operators", "io.goalmanager.operators..", "selector", "io.goalmanager.selector.."),
            level("execution", "io.goalmanager.execution.."),
            level("goal", "io.goalmanager.goal.."),
            level("planner", "io.goalmanager.planner..", "remote", "io.goalmanager.remote.."),
            level("root", "io.goalmanager"),
            level("service", "io.goalmanager.service..", "editor", "io.goalmanager.editor..",
                    "testing", "io.goalmanager.testing..", "demo", "io.goalmanager.demo.."),
            level("cli", "io.goalmanager.cli.."));

    private Layers() {
    }

    private static Map<String, String> level(String... nameAndPackage) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < nameAndPackage.length; i += 2) {
            m.put(nameAndPackage[i], nameAndPackage[i + 1]);
        }
        return m;
    }

    /** Every layer, with the levels above as the only ones that may use it. */
    static LayeredArchitecture layers() {
        LayeredArchitecture a = layeredArchitecture().consideringOnlyDependenciesInLayers().withOptionalLayers(true);
        for (Map<String, String> level : LEVELS) {
            for (Map.Entry<String, String> layer : level.entrySet()) {
                a = a.layer(layer.getKey()).definedBy(layer.getValue());
            }
        }
        for (int i = 0; i < LEVELS.size(); i++) {
            List<String> above = new ArrayList<>();
            for (int j = i + 1; j < LEVELS.size(); j++) {
                above.addAll(LEVELS.get(j).keySet());
            }
            for (String name : LEVELS.get(i).keySet()) {
                a = above.isEmpty() ? a.whereLayer(name).mayNotBeAccessedByAnyLayer()
                        : a.whereLayer(name).mayOnlyBeAccessedByLayers(above.toArray(String[]::new));
            }
        }
        return a;
    }

    /**
     * No cycles between the project's packages: a slice is one package, except that
     * {@code execution} and its {@code execution.nodes.*} are one (the interpreter runs the nodes and
     * the nodes call back into it through {@code Node}).
     */
    static ArchRule noCycles() {
        return slices().assignedFrom(new SliceAssignment() {
            @Override
            public SliceIdentifier getIdentifierOf(JavaClass c) {
                String p = c.getPackageName();
                if (p.equals("io.goalmanager")) {
                    return SliceIdentifier.of("root");
                }
                if (!p.startsWith("io.goalmanager.")) {
                    return SliceIdentifier.ignore();
                }
                String rest = p.substring("io.goalmanager.".length());
                // the node classes and the interpreter call each other by design (Node's helpers)
                return SliceIdentifier.of(rest.startsWith("execution.") ? "execution" : rest);
            }

            @Override
            public String getDescription() {
                return "the packages of io.goalmanager";
            }
        }).should().beFreeOfCycles();
    }
}
