! General profiles through the Fortran module: the paper's flat punch with
! rounded edges as a table (d on a knot: the spline is the profile) and as
! a bind(C) function give the closed form's c*, a(0), a_inf and W_inf (the
! tolerances of tests/unit/test_profile_general.c: 1e-11 for the table,
! 1e-10 for the function); a bad table comes back through ierr.
module profile_shapes
  use, intrinsic :: iso_c_binding
  implicit none
contains
  function punch(x, user, f, fprime) bind(C) result(rc)
    real(c_double), value :: x
    type(c_ptr), value :: user
    real(c_double), intent(out) :: f, fprime
    integer(c_int) :: rc
    real(c_double), pointer :: d
    call c_f_pointer(user, d)
    fprime = max(0.0d0, x - d)
    f = 0.5d0 * fprime**2
    rc = 0
  end function
end module

program profile
  use, intrinsic :: iso_c_binding
  use fretwear
  use profile_shapes
  implicit none
  type(fw_params_t) :: prm
  type(fw_case_t) :: ref, cs
  real(c_double), target :: d = 0.002d0
  real(c_double) :: x(49), f(49), tol
  integer, parameter :: keys(4) = [FW_SCALAR_C_STAR, FW_SCALAR_A0, &
                                   FW_SCALAR_A_INF, FW_SCALAR_W_REMOVED_INF]
  integer :: k, way, ierr
  character(:), allocatable :: msg

  call prm%create(FW_UNITS_DIMENSIONLESS)
  call prm%set(FW_P_BAR, 0.631d-5)
  call prm%set(FW_Q_BAR, 0.31d-5)
  call prm%set(FW_KW_BAR, 0.0495d0)
  call prm%set(FW_GAMMA, 0.0d0)
  call prm%set(FW_NODES, 64.0d0)
  call prm%set(FW_D_BAR, d)
  call ref%create(prm)

  ! a set with d and a profile is refused: back to the profile alone
  call prm%destroy()
  call prm%create(FW_UNITS_DIMENSIONLESS)
  call prm%set(FW_P_BAR, 0.631d-5)
  call prm%set(FW_Q_BAR, 0.31d-5)
  call prm%set(FW_KW_BAR, 0.0495d0)
  call prm%set(FW_GAMMA, 0.0d0)
  call prm%set(FW_NODES, 64.0d0)
  do k = 1, 49
    x(k) = 0.012d0 * (k - 1) / 48
    f(k) = 0.5d0 * max(0.0d0, x(k) - d)**2
  end do
  do way = 1, 2
    if (way == 1) then
      call prm%set_profile_table(x, f)
      tol = 1d-11
    else
      call prm%set_profile_function(punch, c_loc(d))
      tol = 1d-10
    end if
    call cs%create(prm)
    do k = 1, 4
      if (abs(cs%scalar(keys(k)) / ref%scalar(keys(k)) - 1) > tol) then
        print '(a, i0, a, i0, 2es24.16)', 'way ', way, ' scalar ', keys(k), &
          cs%scalar(keys(k)), ref%scalar(keys(k))
        error stop 1
      end if
    end do
    call cs%destroy()
  end do

  f(5) = -1.0d0 ! decreasing: refused, named as point 5 (counted from 1)
  call prm%set_profile_table(x, f, ierr)
  msg = prm%errmsg()
  if (ierr /= FW_ERR_BAD_PARAM .or. index(msg, 'point 5 has f') == 0) then
    print '(a, i0, 2a)', 'ierr = ', ierr, ': ', msg
    error stop 1
  end if
  deallocate(msg) ! a main program's allocatables are never freed otherwise
  call prm%set_profile_table(x(1:3), f(1:3), ierr)
  if (ierr /= FW_ERR_BAD_PARAM) error stop 1
  call prm%clear_profile()
  call cs%create(prm, ierr) ! (7.1) without d: d_bar is missing
  if (ierr /= FW_ERR_MISSING_PARAM) error stop 1
  call ref%destroy()
  call prm%destroy()
  print '(a)', 'profile: ok'
end program
