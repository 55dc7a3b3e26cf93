package io.goalmanager;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.core.importer.Location;
import com.tngtech.archunit.lang.EvaluationResult;
import io.goalmanager.db.ForbiddenImportFixture;
import io.goalmanager.fol.UpwardImportFixture;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

import static org.assertj.core.api.Assertions.assertThat;

/** The layers and the absence of package cycles (docs/architecture.md, "Layers"), on the main classes. */
class ArchitectureTest {
    private static JavaClasses main;

    @BeforeAll
    static void importMainClasses() {
        main = new ClassFileImporter().withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                .importPackages("io.goalmanager");
    }

    @Test
    void everyLayerUsesOnlyTheLayersBelowIt() {
        Layers.layers().check(main);
    }

    @Test
    void noPackageCycles() {
        Layers.noCycles().check(main);
    }

    @Test
    void theTableCoversEveryPackage() {
        assertThat(main.stream().map(c -> c.getPackageName()).distinct())
                .allSatisfy(p -> assertThat(Layers.LEVELS.stream().flatMap(l -> l.values().stream())
                        .anyMatch(pattern -> covers(pattern, p))).as("layer of " + p).isTrue());
    }

    /** The rules on the main classes plus the two fixtures of the test sources, which import upwards. */
    @Test
    void aForbiddenImportFailsBothRules() {
        JavaClasses withFixtures = new ClassFileImporter()
                .withImportOption(ArchitectureTest::mainOrFixture)
                .importPackages("io.goalmanager");
        assertThat(withFixtures.contain(UpwardImportFixture.class)).isTrue();
        assertThat(withFixtures.contain(ForbiddenImportFixture.class)).isTrue();

        EvaluationResult layers = Layers.layers().evaluate(withFixtures);
        assertThat(layers.hasViolation()).isTrue();
        assertThat(layers.getFailureReport().getDetails())
                .anyMatch(d -> d.contains(UpwardImportFixture.class.getName()) && d.contains("io.goalmanager.belief."))
                .anyMatch(d -> d.contains(ForbiddenImportFixture.class.getName()) && d.contains("io.goalmanager.goal."))
                .allMatch(d -> d.contains("Fixture"));

        EvaluationResult cycles = Layers.noCycles().evaluate(withFixtures);
        assertThat(cycles.hasViolation()).isTrue();
        assertThat(String.join("\n", cycles.getFailureReport().getDetails()))
                .contains(UpwardImportFixture.class.getName(), ForbiddenImportFixture.class.getName());
    }

    private static boolean mainOrFixture(Location location) {
        return ImportOption.Predefined.DO_NOT_INCLUDE_TESTS.includes(location) || location.contains("ImportFixture");
    }

    private static boolean covers(String pattern, String pkg) {
        return pattern.endsWith("..") ? pkg.equals(pattern.substring(0, pattern.length() - 2))
                || pkg.startsWith(pattern.substring(0, pattern.length() - 1)) : pkg.equals(pattern);
    }
}
