C     SUBROUTINE CALL: one feature, prints  name => value
      X = 2.
      CALL TWICE(X, Y)
      TYPE 10, Y
   10 FORMAT($CALL => $F10.4)
      END
      SUBROUTINE TWICE(A, B)
      B = 2.*A
      RETURN
      END
