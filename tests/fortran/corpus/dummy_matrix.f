C     DUMMY MATRIX: one feature, prints  name => value
      DIMENSION B(2,3)
      DO 10 J = 1, 3
      DO 10 I = 1, 2
   10 B(I,J) = 10*I + J
      CALL PICK(B, 2, 3, X)
      TYPE 20, X
   20 FORMAT($DUMMAT => $F10.4)
      END
      SUBROUTINE PICK(C, I, J, Y)
      DIMENSION C(2,3)
      Y = C(I,J)
      RETURN
      END
