<?xml version="1.0" encoding="UTF-8"?>
<!-- Test logging: op:log lines are captured by ScriptRun's listener, not printed; the Goal
     Manager's own warnings and errors still go to stderr, so an unexpected one shows in the run.
     A test that provokes a logged failure captures and asserts it with testsupport.LogCapture
     (docs/architecture.md, "Tests"); no logger of the Goal Manager is turned off here. -->
<Configuration status="WARN" shutdownHook="disable">
  <Appenders>
    <Console name="stderr" target="SYSTEM_ERR">
      <PatternLayout pattern="%-5level %d{HH:mm:ss.SSS} [%t] %c{1} %notEmpty{[goal %X{goal}] }%msg%n"/>
    </Console>
  </Appenders>
  <Loggers>
    <Logger name="asl" level="off" additivity="false"/>
    <Logger name="io.goalmanager.trace" level="error"/>
    <!-- as in the jar: PDDL4J's memory agent complains on every search -->
    <Logger name="fr.uga.pddl4j.util.MemoryAgent" level="off"/>
    <!-- as in the jar's log4j2.xml, so that tests of these loggers see them configured -->
    <Logger name="belief" level="info" additivity="false">
      <AppenderRef ref="stderr"/>
    </Logger>
    <Logger name="io.goalmanager.service.access" level="info" additivity="false">
      <AppenderRef ref="stderr"/>
    </Logger>
    <!-- Jetty (the HTTP server) logs through SLF4J, which log4j-slf4j2-impl hands to log4j2: warnings only. -->
    <Logger name="org.eclipse.jetty" level="warn"/>
    <Root level="warn">
      <AppenderRef ref="stderr"/>
    </Root>
  </Loggers>
</Configuration>
