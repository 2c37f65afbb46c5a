C     COMMON EQUIV: one feature, prints  name => value
      DIMENSION C(4)
      COMMON C
      EQUIVALENCE (X,C(3))
      C(3) = 4.5
      TYPE 10, X
   10 FORMAT($EQUIV => $F10.4)
      STOP
      END
