// ASL, the action script language of the Goal Manager.
//
// Accepts the constructs of DIARC's Goal Manager documentation (template, specs, control elements, imports and
// aliases) and the newer public dialect (pre obs/infer, obligation, ~p, typed ?x:type, declarations
// initialised by calls, actor prefixes, tsc:, onInterrupt, recovery, number suffixes, block
// comments). Semantic checks (unknown types, statuses, settings, misplaced items) are made by
// AslLoader on the parse tree, so that every problem gets a plain message with its position.
grammar ASL;

// ---------------------------------------------------------------- parser

script : importDecl* actionDef* EOF ;

importDecl : IMPORT qualifiedName (AS ident)? ';' ;

qualifiedName : ident ('.' ident)* ;

javaType : qualifiedName typeArgs? ('[' ']')* ;

typeArgs : '<' javaType (',' javaType)* '>' ;

actionDef : '(' outs=roleList? ')' '=' ident description? '(' ins=roleList? ')' body ;

description : '[' STRING ']' ;

roleList : role (',' role)* ;

role : javaType roleName ('=' value)? ;

roleName : GVAR | LVAR | ident ;

body : '{' item* '}' ;

item
    : setting
    | conditionsBlock
    | effectsBlock
    | locksDecl
    | observesDecl
    | interruptsBlock
    | recoveryBlock
    | statement
    ;

setting : ident '=' NUMBER ';' ;

conditionsBlock : CONDITIONS ':' '{' conditionItem* '}' ;

conditionItem : orBlock | condition ;

orBlock : OR ':' '{' condition* '}' ;

condition : conditionKind observeFlag? ':' predicate ';' ;

// pre, overall or obligation; any other name is reported by the loader (with a suggestion), which
// reads better than a syntax error and does not derail the rest of the file.
conditionKind : ident ;

observeFlag : TRUE | FALSE | OBS | INFER ;

effectsBlock : EFFECTS ':' '{' effect* '}' ;

effect : effectKind observeFlag? ':' predicate ';' ;

// always, success, failure or nonperf; other names are reported by the loader.
effectKind : ident ;

locksDecl : LOCKS ':' ident (',' ident)* ';' ;

observesDecl : OBSERVES ':' predicate (',' predicate)* ';' ;

interruptsBlock : ONINTERRUPT ':' '{' hook* '}' ;

hook : hookKind ':' (call | RESET) ';' ;

hookKind : CANCEL | SUSPEND | RESUME ;

recoveryBlock : RECOVERY ':' '{' recoveryField* '}' ;

recoveryField : ident ':' '{' (value (',' value)*)? '}' ';'? ;

block : '{' item* '}' ;

// Each labelled alternative is built by its visit in StatementBuilder (the same for value in
// ExpressionBuilder): a new alternative needs one there, or loading it fails with an
// IllegalStateException naming it.
statement
    : declaration                                                         # declStmt
    | IF '(' cond ')' block (ELSEIF '(' cond ')' block)* (ELSE block)?    # ifStmt
    | WHILE '(' cond ')' block                                            # whileStmt
    | DO block WHILE '(' cond ')' ';'                                     # doWhileStmt
    | FOR '(' forInit ';' forCond ';' forUpdate ')' block                 # forStmt
    | FOREACH '(' variable ':' value ')' block                            # foreachStmt
    | TRY block catchClause* (FINALLY block)?                             # tryStmt
    | EXIT ('(' (value (',' value)?)? ')')? ';'                           # exitStmt
    | RETURN ';'                                                          # returnStmt
    | (targets '=')? ASYNC block ';'?                                     # asyncStmt
    | (targets '=')? join ';'                                             # joinStmt
    | (targets '=')? call ';'                                             # callStmt
    | variable '=' value ';'                                              # assignStmt
    ;

declaration : javaType variable ('=' (ASYNC block | join | call | value))? ';' ;

targets : variable | '(' variable (',' variable)* ')' ;

variable : GVAR | LVAR ;

join : JOIN '(' value (',' value)? ')' ;

call : (actorPrefix '.')? callKind ':' callName ('(' (value (',' value)*)? ')')? ;

actorPrefix : GVAR | LVAR | STRING | ident ;

callKind : ACT | OP | TSC | GOAL | OBS | STATE ;

// A variable as the name holds the whole predicate: goal:!state; (DIARC scripts build goals at run time).
callName : ident | opSymbol | variable ;

opSymbol : '+' | '-' | '*' | '/' | '%' | '++' | '--' | '==' | '!=' | '!' | '||' | '&&'
         | '<' | '<=' | '>' | '>=' | '+=' | '-=' | '*=' | '/=' ;

cond : andCond ('||' andCond)* ;

andCond : unaryCond ('&&' unaryCond)* ;

unaryCond
    : '~' unaryCond
    | '(' cond ')'
    | TRUE
    | FALSE
    | call
    | variable
    ;

forInit : variable ('=' value)? ;

forCond : variable cmpOp value ;

cmpOp : LT | LE | GT | GE | LEQ | GEQ | '==' | '!=' | '<' | '<=' | '>' | '>=' ;

forUpdate
    : variable ('++' | '--')
    | variable ('+=' | '-=' | '*=' | '/=') value
    | variable '=' call
    ;

catchClause : CATCH '(' (ident (',' variable)? | variable)? ')' block ;

// A predicate as in conditions and effects: p(x), ~p(x), not(p(x)); a bare name is nullary.
predicate : '~'? ident ('(' (value (',' value)*)? ')')? ;

// Arguments, defaults and predicate arguments.
value
    : '~'? ident '(' (value (',' value)*)? ')'    # termValue
    | variable                                    # varValue
    | NUMBER                                      # numberValue
    | STRING                                      # stringValue
    | TRUE                                        # trueValue
    | FALSE                                       # falseValue
    | ident ':' ident                             # typedValue
    | qualifiedName                               # nameValue
    ;

// Keywords are names wherever a name is expected (predicates called goal(x), a setting named cost).
ident
    : NAME
    | IMPORT | AS | ACT | OP | TSC | GOAL | OBS | STATE | INFER | OR | PRE | OVERALL | OBLIGATION
    | CONDITIONS | EFFECTS | ALWAYS | SUCCESS | FAILURE | NONPERF | OBSERVES | RECOVERY | LOCKS
    | ONINTERRUPT | CANCEL | SUSPEND | RESUME | RESET | IF | ELSEIF | ELSE | WHILE | DO | FOR
    | FOREACH | EXIT | TRY | CATCH | FINALLY | RETURN | ASYNC | JOIN | LT | LE | GT | GE | LEQ | GEQ
    ;

// ---------------------------------------------------------------- lexer

IMPORT : 'import' ;
AS : 'as' ;
ACT : 'act' ;
OP : 'op' ;
TSC : 'tsc' ;
GOAL : 'goal' ;
OBS : 'obs' ;
STATE : 'state' ;
INFER : 'infer' ;
OR : 'or' ;
PRE : 'pre' ;
OVERALL : 'overall' ;
OBLIGATION : 'obligation' ;
CONDITIONS : 'conditions' ;
EFFECTS : 'effects' ;
ALWAYS : 'always' ;
SUCCESS : 'success' ;
FAILURE : 'failure' ;
NONPERF : 'nonperf' ;
OBSERVES : 'observes' ;
RECOVERY : 'recovery' ;
LOCKS : 'locks' ;
ONINTERRUPT : 'onInterrupt' ;
CANCEL : 'cancel' ;
SUSPEND : 'suspend' ;
RESUME : 'resume' ;
RESET : 'reset' ;
IF : 'if' ;
ELSEIF : 'elseif' ;
ELSE : 'else' ;
WHILE : 'while' ;
DO : 'do' ;
FOR : 'for' ;
FOREACH : 'foreach' ;
TRUE : 'true' ;
FALSE : 'false' ;
EXIT : 'exit' ;
TRY : 'try' ;
CATCH : 'catch' ;
FINALLY : 'finally' ;
RETURN : 'return' ;
ASYNC : 'async' ;
JOIN : 'join' ;
LT : 'lt' ;
LE : 'le' ;
GT : 'gt' ;
GE : 'ge' ;
LEQ : 'leq' ;
GEQ : 'geq' ;

// ?role and !local variables, optionally with a semantic type: ?obj:physobj
GVAR : '?' NAMESTART NAMEPART* (':' NAMESTART NAMEPART*)? ;
LVAR : '!' NAMESTART NAMEPART* (':' NAMESTART NAMEPART*)? ;

NUMBER : '-'? (DIGIT+ ('.' DIGIT+)? | '.' DIGIT+) ([eE] [+-]? DIGIT+)? [lLfFdD]? ;

NAME : NAMESTART NAMEPART* ;

STRING : '"' ( '\\' . | ~["\\] )* '"' ;

// A string without its closing quote (reported by the loader as unterminated).
BAD_STRING : '"' ( '\\' . | ~["\\] )* ;

LINE_COMMENT : '//' ~[\r\n]* -> skip ;
BLOCK_COMMENT : '/*' .*? '*/' -> skip ;

// A block comment that is never closed: it can only match when no '*/' follows, so a closed comment
// is always the (shorter) BLOCK_COMMENT. Reported by the loader as unterminated.
BAD_COMMENT : '/*' ( ~'*' | '*'+ ~[*/] )* '*'* EOF ;
WS : [ \t\r\n\f]+ -> skip ;

SEMI : ';' ;
COLON : ':' ;
COMMA : ',' ;
DOT : '.' ;
LPAREN : '(' ;
RPAREN : ')' ;
LBRACE : '{' ;
RBRACE : '}' ;
LBRACK : '[' ;
RBRACK : ']' ;
ASSIGN : '=' ;
PLUSPLUS : '++' ;
MINUSMINUS : '--' ;
PLUSEQ : '+=' ;
MINUSEQ : '-=' ;
STAREQ : '*=' ;
SLASHEQ : '/=' ;
PLUS : '+' ;
MINUS : '-' ;
STAR : '*' ;
SLASH : '/' ;
PERCENT : '%' ;
EQEQ : '==' ;
NEQ : '!=' ;
BANG : '!' ;
OROR : '||' ;
ANDAND : '&&' ;
LTE : '<=' ;
GTE : '>=' ;
LANGLE : '<' ;
RANGLE : '>' ;
TILDE : '~' ;

// Anything else is reported by the loader as an unexpected character.
UNEXPECTED : . ;

fragment NAMESTART : [a-zA-Z_$] ;
fragment NAMEPART : [a-zA-Z0-9_$] ;
fragment DIGIT : [0-9] ;
