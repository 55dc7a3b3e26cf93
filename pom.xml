<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>io.goalmanager</groupId>
  <artifactId>goal-manager</artifactId>
  <version>0.1.0</version>
  <packaging>jar</packaging>
  <name>goal-manager</name>
  <description>Goal Manager: manages and executes the goals of robots and other agents.</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <antlr.version>4.13.2</antlr.version>
    <log4j.version>2.26.1</log4j.version>
    <jackson.version>2.23.0</jackson.version>
    <junit.version>5.14.3</junit.version>
    <main.class>io.goalmanager.cli.Main</main.class>
    <!-- remote components (io.goalmanager.remote): gRPC and the protobuf runtime its generated code needs -->
    <grpc.version>1.85.1</grpc.version>
    <protobuf.version>4.33.5</protobuf.version>
    <!-- JVM options of the forked test JVMs beyond -Xss8m. Native access: gRPC's Netty loads its
         native transport, which JDK 22+ warns about unless allowed (JDK 17 accepts the option too).
         The profile jdk23+ adds the one for protobuf's sun.misc.Unsafe use. -->
    <test.jvm.flags>--enable-native-access=ALL-UNNAMED</test.jvm.flags>
  </properties>

  <!-- What a user of the library gets (see docs/embedding.md):
       * compile: what every Goal Manager needs - the ASL parser (ANTLR), the belief (tuProlog), the
         logging API (log4j-api), JSON (Jackson, for the HTTP/JSON API), the command-line options
         (picocli, also behind GoalManagerImpl.fromArgs).
       * optional: what one feature needs; a user who wants the feature declares the dependency.
         Without it the feature fails with a message naming the dependency (planner.Planners,
         editor.GoalManagerEditor; OptionalDependenciesTest checks both).
       The command line's jar (classifier "all", target/goal-manager.jar) holds all of them.

       Adding a dependency: put it in <dependencies> below, its version
       in <properties>. When the enforcer's dependencyConvergence rule (in <build>) then fails, pin
       the version that should win in <dependencyManagement>: a BOM for a family of modules, one
       entry per single artifact, each with the reason. Exclusions only for jars that bundle or
       duplicate classes (PDDL4J below). Tried on a scratch copy of this pom: Jetty 12.1
       (jetty-server) converges as it is; gRPC 1.85 (grpc-netty-shaded, grpc-stub, grpc-protobuf)
       with protobuf-java 4.x needs the grpc-bom and protobuf-bom imports (grpc-protobuf and
       proto-google-common-protos ask for protobuf-java 3.25.x) and two pins:
       com.google.errorprone:error_prone_annotations 2.50.0 (guava asks for 2.47.0) and
       com.google.code.gson:gson 2.14.0 (tuProlog asks for 2.6.2, grpc-core for 2.14.0). -->
  <dependencyManagement>
    <dependencies>
      <!-- Whole families that must move together: each BOM pins every module of its family. -->
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <!-- remote components: gRPC's BOM keeps its modules on one version -->
      <dependency>
        <groupId>io.grpc</groupId>
        <artifactId>grpc-bom</artifactId>
        <version>${grpc.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <!-- protobuf-java at the version of the protoc that generates our code (grpc-protobuf and
           proto-google-common-protos ask for 3.25.x) -->
      <dependency>
        <groupId>com.google.protobuf</groupId>
        <artifactId>protobuf-bom</artifactId>
        <version>${protobuf.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <!-- Single artifacts asked for in two versions: the newer one wins. guava asks for 2.47.0,
           grpc for 2.50.0. -->
      <dependency>
        <groupId>com.google.errorprone</groupId>
        <artifactId>error_prone_annotations</artifactId>
        <version>2.50.0</version>
      </dependency>
      <!-- tuProlog asks for 2.6.2, grpc-core for 2.14.0; tuProlog uses only gson's stable core API -->
      <dependency>
        <groupId>com.google.code.gson</groupId>
        <artifactId>gson</artifactId>
        <version>2.14.0</version>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.antlr</groupId>
      <artifactId>antlr4-runtime</artifactId>
      <version>${antlr.version}</version>
    </dependency>
    <dependency>
      <groupId>it.unibo.alice.tuprolog</groupId>
      <artifactId>tuprolog</artifactId>
      <version>3.3.0</version>
    </dependency>
    <dependency>
      <groupId>org.apache.logging.log4j</groupId>
      <artifactId>log4j-api</artifactId>
      <version>${log4j.version}</version>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>${jackson.version}</version>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>4.7.7</version>
    </dependency>

    <!-- The logging implementation: the command line's (with src/main/cli/log4j2.xml, in the
         "all" jar only); a library user brings their own. Runtime: no code here compiles against it. -->
    <dependency>
      <groupId>org.apache.logging.log4j</groupId>
      <artifactId>log4j-core</artifactId>
      <version>${log4j.version}</version>
      <scope>runtime</scope>
      <optional>true</optional>
    </dependency>
    <!-- The editor (io.goalmanager.editor, -editor). -->
    <dependency>
      <groupId>com.fifesoft</groupId>
      <artifactId>rsyntaxtextarea</artifactId>
      <version>3.6.0</version>
      <optional>true</optional>
    </dependency>
    <!-- The planner (io.goalmanager.planner). Its jar is a fat jar that also holds log4j 2.11,
         json-simple, JUnit 4 and hamcrest classes and a log4j2.xml: declared after log4j so that
         2.26.1 comes first on the class path, its transitive copies excluded, and only its own
         classes shaded into the "all" jar (see the shade filter below). docs/embedding.md says
         what a library user who wants the planner adds. -->
    <dependency>
      <groupId>com.github.pellierd</groupId>
      <artifactId>pddl4j</artifactId>
      <version>3.8.3</version>
      <optional>true</optional>
      <exclusions>
        <exclusion>
          <groupId>org.apache.logging.log4j</groupId>
          <artifactId>*</artifactId>
        </exclusion>
        <exclusion>
          <groupId>com.googlecode.json-simple</groupId>
          <artifactId>json-simple</artifactId>
        </exclusion>
      </exclusions>
    </dependency>
    <!-- The JUnit 5 kit for script tests (io.goalmanager.testing): its extension and dynamic tests.
         Users have JUnit in their own test scope; TestGoalManager and the assertions need nothing. -->
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter-api</artifactId>
      <optional>true</optional>
    </dependency>

    <!-- HTTP server of the service (io.goalmanager.service): Jetty 12 core, no servlets. Jetty logs
         through SLF4J; log4j's SLF4J 2 provider sends those lines to log4j2 (no "no SLF4J provider"
         warning, and log4j2.xml sets their level). -->
    <dependency>
      <groupId>org.eclipse.jetty</groupId>
      <artifactId>jetty-server</artifactId>
      <version>12.1.15</version>
    </dependency>
    <!-- A logging binding is the application's choice, not a library's: runtime and optional, so
         it is in the command line's "all" jar but not forced on users of the library. -->
    <dependency>
      <groupId>org.apache.logging.log4j</groupId>
      <artifactId>log4j-slf4j2-impl</artifactId>
      <version>${log4j.version}</version>
      <scope>runtime</scope>
      <optional>true</optional>
    </dependency>

    <!-- remote components (io.goalmanager.remote, src/main/proto): gRPC over its shaded Netty, so that
         no Netty reaches users' class paths; protobuf-java raised to the version of the protoc that
         generates the code (gRPC itself asks for 3.25, and 4.x generated code needs a 4.x runtime) -->
    <dependency>
      <groupId>io.grpc</groupId>
      <artifactId>grpc-netty-shaded</artifactId>
    </dependency>
    <dependency>
      <groupId>io.grpc</groupId>
      <artifactId>grpc-protobuf</artifactId>
    </dependency>
    <dependency>
      <groupId>io.grpc</groupId>
      <artifactId>grpc-stub</artifactId>
    </dependency>
    <dependency>
      <groupId>com.google.protobuf</groupId>
      <artifactId>protobuf-java</artifactId>
      <version>${protobuf.version}</version>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- runs test classes from tests (the JUnit kit's own tests) -->
    <dependency>
      <groupId>org.junit.platform</groupId>
      <artifactId>junit-platform-launcher</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- the benchmarks' baseline only (bin/bench goals runs Jason's many-goals scenario beside ours);
         no test uses it. Its JADE dependency is for Jason's own multi-agent platform, not needed here. -->
    <dependency>
      <groupId>io.github.jason-lang</groupId>
      <artifactId>jason-interpreter</artifactId>
      <version>3.2.1</version>
      <scope>test</scope>
      <exclusions>
        <exclusion>
          <groupId>net.sf.ingenias</groupId>
          <artifactId>jade</artifactId>
        </exclusion>
      </exclusions>
    </dependency>
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-core</artifactId>
      <version>3.27.7</version>
      <scope>test</scope>
    </dependency>
    <!-- the architecture test: layers and package cycles (docs/architecture.md) -->
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <version>1.5.0</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <testResources>
      <testResource>
        <directory>src/test/resources</directory>
      </testResource>
      <!-- the command line's log4j2.xml, for tests that start the command line in a child JVM -->
      <testResource>
        <directory>src/main/cli</directory>
      </testResource>
    </testResources>
    <plugins>
      <!-- Checked on every build (validate): one version of each dependency in the whole tree,
           a Java and a Maven that can build this. See the note above <dependencyManagement>. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <version>3.6.2</version>
        <executions>
          <execution>
            <id>enforce</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <dependencyConvergence/>
                <banDuplicatePomDependencyVersions/>
                <requireJavaVersion>
                  <version>[17,)</version>
                </requireJavaVersion>
                <requireMavenVersion>
                  <version>[3.6.3,)</version>
                </requireMavenVersion>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.antlr</groupId>
        <artifactId>antlr4-maven-plugin</artifactId>
        <version>${antlr.version}</version>
        <configuration>
          <sourceDirectory>${basedir}/src/main/antlr</sourceDirectory>
          <!-- AslLoader's builders dispatch over the labelled alternatives with the generated visitor -->
          <visitor>true</visitor>
          <listener>false</listener>
        </configuration>
        <executions>
          <execution>
            <goals><goal>antlr4</goal></goals>
          </execution>
        </executions>
      </plugin>
      <!-- remote components: Java code for src/main/proto, generated at build time (never committed);
           the plugin fetches protoc and the gRPC generator for this platform through Maven -->
      <plugin>
        <groupId>io.github.ascopes</groupId>
        <artifactId>protobuf-maven-plugin</artifactId>
        <version>3.10.3</version>
        <configuration>
          <protocVersion>${protobuf.version}</protocVersion>
          <sourceDirectories>
            <sourceDirectory>${project.basedir}/src/main/proto</sourceDirectory>
          </sourceDirectories>
          <binaryMavenPlugins>
            <binaryMavenPlugin>
              <groupId>io.grpc</groupId>
              <artifactId>protoc-gen-grpc-java</artifactId>
              <version>${grpc.version}</version>
              <options>@generated=omit</options>
            </binaryMavenPlugin>
          </binaryMavenPlugins>
        </configuration>
        <executions>
          <execution>
            <goals><goal>generate</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <release>17</release>
          <parameters>true</parameters>
          <compilerArgs>
            <arg>-Xlint:unchecked</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.4</version>
        <configuration>
          <trimStackTrace>true</trimStackTrace>
          <argLine>-Xss8m ${test.jvm.flags}</argLine>
          <systemPropertyVariables>
            <!-- what LibraryArtifactTest builds and installs: this project's version -->
            <goalmanager.version>${project.version}</goalmanager.version>
            <!-- what it seeds its own local repository from -->
            <goalmanager.localRepository>${settings.localRepository}</goalmanager.localRepository>
          </systemPropertyVariables>
        </configuration>
      </plugin>
      <!-- The library: target/goal-manager-VERSION.jar, this project's classes only. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
        <configuration>
          <archive>
            <manifestEntries>
              <Implementation-Title>${project.name}</Implementation-Title>
              <Implementation-Version>${project.version}</Implementation-Version>
              <Automatic-Module-Name>io.goalmanager</Automatic-Module-Name>
            </manifestEntries>
          </archive>
        </configuration>
      </plugin>
      <!-- -sources and -javadoc jars (skip them with -Dmaven.source.skip -Dmaven.javadoc.skip, as
           bin/goal-manager does when it only needs the command line). -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-source-plugin</artifactId>
        <version>3.3.1</version>
        <executions>
          <execution>
            <id>attach-sources</id>
            <goals><goal>jar-no-fork</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-javadoc-plugin</artifactId>
        <version>3.11.2</version>
        <configuration>
          <release>17</release>
          <quiet>true</quiet>
          <!-- a plain class-path javadoc (Automatic-Module-Name would make it a module page) -->
          <legacyMode>true</legacyMode>
          <!-- broken references, HTML and syntax are errors; a public member without a comment is not -->
          <doclint>all,-missing</doclint>
          <failOnWarnings>false</failOnWarnings>
          <links>
            <link>https://docs.oracle.com/en/java/javase/17/docs/api/</link>
          </links>
          <detectOfflineLinks>false</detectOfflineLinks>
          <offline>true</offline>
        </configuration>
        <executions>
          <execution>
            <id>attach-javadocs</id>
            <goals><goal>jar</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-install-plugin</artifactId>
        <version>3.1.4</version>
      </plugin>
      <!-- The command line's self-contained jar: attached with classifier "all"
           (goal-manager-VERSION-all.jar in a repository) and written as target/goal-manager.jar,
           which bin/goal-manager, bin/bench and `java -jar` use. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <shadedArtifactAttached>true</shadedArtifactAttached>
              <shadedClassifierName>all</shadedClassifierName>
              <finalName>goal-manager</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <artifactSet>
                <!-- the JUnit kit is for tests: the command line needs no JUnit -->
                <excludes>
                  <exclude>org.junit.*:*</exclude>
                  <exclude>org.opentest4j:*</exclude>
                  <exclude>org.apiguardian:*</exclude>
                </excludes>
              </artifactSet>
              <filters>
                <filter>
                  <!-- only PDDL4J's own classes (and json-simple, which it uses): its bundled
                       log4j 2.11, JUnit, hamcrest and log4j2.xml must not reach the jar -->
                  <artifact>com.github.pellierd:pddl4j</artifact>
                  <includes>
                    <include>fr/uga/pddl4j/**</include>
                    <include>org/json/simple/**</include>
                    <include>LICENSE.txt</include>
                  </includes>
                </filter>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/MANIFEST.MF</exclude>
                    <exclude>META-INF/DEPENDENCIES</exclude>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                    <exclude>module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>${main.class}</mainClass>
                  <manifestEntries>
                    <Multi-Release>true</Multi-Release>
                    <Implementation-Version>${project.version}</Implementation-Version>
                    <!-- java -jar on JDK 22+: gRPC's Netty may load its native transport without a warning -->
                    <Enable-Native-Access>ALL-UNNAMED</Enable-Native-Access>
                  </manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ApacheLicenseResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ApacheNoticeResourceTransformer"/>
                <!-- the command line's logging configuration: only in this jar, never in the library -->
                <transformer implementation="org.apache.maven.plugins.shade.resource.IncludeResourceTransformer">
                  <resource>log4j2.xml</resource>
                  <file>${basedir}/src/main/cli/log4j2.xml</file>
                </transformer>
              </transformers>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- JDK 23 and later warn once per process when a library uses sun.misc.Unsafe's memory access
         (protobuf does, in the remote components' tests); the option exists only there. -->
    <profile>
      <id>jdk23+</id>
      <activation><jdk>[23,)</jdk></activation>
      <properties>
        <test.jvm.flags>--enable-native-access=ALL-UNNAMED --sun-misc-unsafe-memory-access=allow</test.jvm.flags>
      </properties>
    </profile>
  </profiles>
</project>
